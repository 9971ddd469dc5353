// Pixel reconstruction filters. Film positions are drawn from the filter itself (filter
// importance sampling, as pbrt-v4 does), so every sample lands in one pixel with a weight
// f/pdf normalised by the integral of |f| as sampled: exactly 1 for box and triangle, close
// to 1 for the tabulated Gaussian, and signed (close to -1) in the negative lobes of Mitchell
// and Lanczos. E[weight g(p)] = integral(f g) / integral(|f|); a film dividing the weighted
// sum by the sum of weights gets the filtered value whatever the normalisation.
#pragma once

#include <memory>

#include "core/math.h"
#include "core/registry.h"

namespace entropic {

struct FilterSample {
  Point2 p;           // offset from the pixel centre, within [-radius, radius]
  float weight = 1;   // f(p) / (pdf(p) * integral of |f|), see above
};

class Filter {
 public:
  virtual ~Filter() = default;
  virtual Vec2 radius() const = 0;
  virtual float evaluate(Point2 p) const = 0;
  virtual float integral() const = 0;  // of evaluate() over its support
  virtual FilterSample sample(Point2 u) const = 0;
};

struct FilterContext {};

using FilterRegistry = Registry<std::shared_ptr<const Filter>, FilterContext>;
FilterRegistry& filter_registry();

}  // namespace entropic

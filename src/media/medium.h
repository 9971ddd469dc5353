// Participating media (pbrt-v4's Medium): what fills the space between surfaces. A medium
// gives its absorption and scattering coefficients and emission at a point, its
// Henyey-Greenstein phase function, and majorants: upper bounds of its extinction
// sigma_t = sigma_a + sigma_s over pieces of a ray, against which delta and ratio tracking
// sample (media/majorant_tracking.h). Media register here by pbrt name ("homogeneous", ...).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/interaction.h"
#include "core/registry.h"
#include "core/rgb.h"
#include "core/transform.h"
#include "materials/henyey_greenstein.h"

namespace entropic {

// Coefficients per unit of world distance; Le is the emitted radiance, which adds sigma_a * Le
// per unit length (pbrt-v4's emission model).
struct MediumProperties {
  RGB sigma_a, sigma_s;
  RGB Le;
};

// A piece [t0, t1) of a ray (unit direction, so t is distance) over which sigma_t <= sigma_maj.
struct MajorantSegment {
  float t0, t1;
  RGB sigma_maj;
};

// Called for each segment in order; returns false to stop.
using MajorantVisitor = std::function<bool(const MajorantSegment&)>;

class Medium {
 public:
  explicit Medium(float g) : phase_(g) {}
  virtual ~Medium() = default;

  virtual bool is_emissive() const = 0;
  // The coefficients at world-space point `p`.
  virtual MediumProperties at(const Point3& p) const = 0;
  // The majorant segments of `ray` (world space, unit direction) over t in [0, tmax), in
  // order. Parts of the ray where the medium has no density may be left out.
  virtual void majorants(const Ray& ray, float tmax, const MajorantVisitor& visit) const = 0;

  const HenyeyGreenstein& phase() const { return phase_; }

 private:
  HenyeyGreenstein phase_;
};

struct MediumContext {
  Transform medium_to_world;  // the CTM at MakeNamedMedium
  std::string search_directory;
};

using MediumRegistry = Registry<std::shared_ptr<const Medium>, MediumContext>;
MediumRegistry& medium_registry();

}  // namespace entropic

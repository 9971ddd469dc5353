// What a refinement criterion sees of a node (a pixel or sub-pixel): one-pass statistics of
// its samples. Schemes add samples as they are traced (or merge the summaries of quadrants)
// and ask the criterion; nothing per sample is stored or allocated.
#pragma once

#include <array>
#include <span>

#include "core/math.h"
#include "core/rgb.h"
#include "criteria/value_stats.h"

namespace entropic {

// One camera-ray sample as the criteria need it.
struct CriterionSample {
  RGB color;  // linear radiance
  // g(s) = cos(theta) / r^2 at the first hit (eq. 4.7), with theta between the surface normal
  // and the reversed ray direction (pass |cos theta|). Ignored on a miss, where it is taken
  // as 0: the limit r -> infinity, and the suggestion of [A9].
  float geometry = 0;
  // First-hit distance (eq. 2.14); +infinity when the ray missed everything.
  float depth = kInfinity;

  bool missed() const { return depth == kInfinity; }
};

// The statistics a NodeSummary accumulates besides the sample count and the mean colour.
enum Quantities : unsigned {
  kNoQuantities = 0,
  kChannelStats = 1u << 0,    // ValueStats of R, G and B
  kLuminanceStats = 1u << 1,  // ValueStats of Y = 0.2126 R + 0.7152 G + 0.0722 B (eq. 2.53)
  kGeometryStats = 1u << 2,   // ValueStats of g(s)
  kDepthRange = 1u << 3,      // DepthRange of the first hits
  kHalfMean = 1u << 4,        // the mean colour of every second sample (the 2nd, 4th, ...)
  // The luminance's count, sum, sum of squares, min and max only (its ValueStats' sums of
  // x log2 x and of sqrt x stay 0): a logarithm and a square root less per sample for what
  // reads no more (chi-square, the display preset's robust mean). kLuminanceStats covers it.
  kLuminanceMoments = 1u << 5,
  kAllQuantities = 63u,
};
constexpr Quantities operator|(Quantities a, Quantities b) { return Quantities(unsigned(a) | b); }
constexpr bool covers(Quantities have, Quantities need) {
  if (have & kLuminanceStats) have = have | kLuminanceMoments;
  return (have & need) == need;
}

// First-hit distances of the samples that hit something, and the count of those that missed.
struct DepthRange {
  float min = kInfinity, max = 0;
  int hits = 0, misses = 0;
};

class NodeSummary {
 public:
  explicit NodeSummary(Quantities quantities) : quantities_(quantities) {}
  static NodeSummary of(std::span<const CriterionSample> samples, Quantities quantities);

  // Adds a sample, or rejects it (and counts it in dropped()) if a value the summary reads
  // is unusable: a negative, NaN or infinite colour component always; with kGeometryStats a
  // hit whose geometry factor is negative, NaN or infinite; with kGeometryStats or
  // kDepthRange a depth that is negative or NaN. Returns whether the sample was kept.
  bool add(const CriterionSample& sample);
  // Adds the samples of another summary of the same quantities (a std::logic_error if not).
  void merge(const NodeSummary& other);

  Quantities quantities() const { return quantities_; }
  int count() const { return count_; }  // samples kept
  int dropped() const { return dropped_; }
  RGB mean_color() const;
  // With kHalfMean: the mean colour of every second kept sample, an estimate from half of them.
  RGB half_mean_color() const;

  // Valid only for the quantities requested at construction.
  const std::array<ValueStats, 3>& channels() const { return channels_; }
  const ValueStats& luminance() const { return luminance_; }  // also with kLuminanceMoments
  const ValueStats& geometry() const { return geometry_; }
  const DepthRange& depth() const { return depth_; }

 private:
  bool is_valid(const CriterionSample& s) const;

  Quantities quantities_;
  int count_ = 0, dropped_ = 0;
  std::array<double, 3> color_sum_{};
  std::array<double, 3> half_sum_{};  // kHalfMean: of samples 2, 4, ...
  int half_count_ = 0;
  std::array<ValueStats, 3> channels_;
  ValueStats luminance_, geometry_;
  DepthRange depth_;
};

}  // namespace entropic

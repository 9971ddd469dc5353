#include "criteria/node_summary.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace entropic {

NodeSummary NodeSummary::of(std::span<const CriterionSample> samples, Quantities quantities) {
  NodeSummary summary(quantities);
  for (const CriterionSample& s : samples) summary.add(s);
  return summary;
}

bool NodeSummary::is_valid(const CriterionSample& s) const {
  for (int c = 0; c < 3; ++c)
    if (!(s.color[c] >= 0) || !std::isfinite(s.color[c])) return false;
  bool reads_depth = quantities_ & (kGeometryStats | kDepthRange);
  if (reads_depth && !(s.depth >= 0)) return false;  // also rejects NaN
  bool reads_geometry = (quantities_ & kGeometryStats) && !s.missed();
  if (reads_geometry && (!(s.geometry >= 0) || !std::isfinite(s.geometry))) return false;
  return true;
}

bool NodeSummary::add(const CriterionSample& s) {
  if (!is_valid(s)) {
    ++dropped_;
    return false;
  }
  ++count_;
  for (int c = 0; c < 3; ++c) color_sum_[c] += s.color[c];
  if ((quantities_ & kHalfMean) && count_ % 2 == 0) {
    ++half_count_;
    for (int c = 0; c < 3; ++c) half_sum_[c] += s.color[c];
  }
  if (quantities_ & kChannelStats)
    for (int c = 0; c < 3; ++c) channels_[c].add(s.color[c]);
  if (quantities_ & kLuminanceStats)
    luminance_.add(s.color.luminance());
  else if (quantities_ & kLuminanceMoments)
    luminance_.add_moments(s.color.luminance());
  if (quantities_ & kGeometryStats) geometry_.add(s.missed() ? 0.0f : s.geometry);
  if (quantities_ & kDepthRange) {
    if (s.missed()) {
      ++depth_.misses;
    } else {
      ++depth_.hits;
      depth_.min = std::min(depth_.min, s.depth);
      depth_.max = std::max(depth_.max, s.depth);
    }
  }
  return true;
}

void NodeSummary::merge(const NodeSummary& other) {
  if (other.quantities_ != quantities_)
    throw std::logic_error("NodeSummary::merge: summaries of different quantities");
  count_ += other.count_;
  dropped_ += other.dropped_;
  // The merged half is the union of both halves (one sample short of half when both counts
  // are odd).
  half_count_ += other.half_count_;
  for (int c = 0; c < 3; ++c) {
    color_sum_[c] += other.color_sum_[c];
    half_sum_[c] += other.half_sum_[c];
    channels_[c].merge(other.channels_[c]);
  }
  luminance_.merge(other.luminance_);
  geometry_.merge(other.geometry_);
  depth_.min = std::min(depth_.min, other.depth_.min);
  depth_.max = std::max(depth_.max, other.depth_.max);
  depth_.hits += other.depth_.hits;
  depth_.misses += other.depth_.misses;
}

RGB NodeSummary::half_mean_color() const {
  if (half_count_ == 0) return RGB(0);
  return RGB(float(half_sum_[0] / half_count_), float(half_sum_[1] / half_count_),
             float(half_sum_[2] / half_count_));
}

RGB NodeSummary::mean_color() const {
  if (count_ == 0) return RGB(0);
  return RGB(float(color_sum_[0] / count_), float(color_sum_[1] / count_),
             float(color_sum_[2] / count_));
}

}  // namespace entropic

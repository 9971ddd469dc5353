// What the "adaptive" sampler asks of the image loop (integrators/adaptive_render.h): which
// criterion decides where samples go (criteria/criterion.h), under which scheme of the thesis,
// and within which limits. The sample values themselves come from the base sampler that the
// adaptive sampler wraps.
#pragma once

#include <memory>

#include "criteria/criterion.h"

namespace entropic {

class Sampler;

enum class AdaptiveScheme {
  Batch,        // chapter 6: initial samples, then batches while the criterion asks
  Tree,         // section 4.4: the entropy quadtree of each pixel
  Supersample,  // section 4.3: a contrast pass, then the budget in proportion to contrast
};

// How the batch scheme ranks pixels. The thesis' presets, schemes and criteria reproduce its
// tables; the display preset is entropic's improvement on top (integrators/display_priority.h).
enum class AdaptivePreset {
  Display,  // the criterion's spread in display terms, pooled over the neighbours, / n
  Thesis,   // the criterion's value as the thesis defines it
  Cycles,   // the criterion's value dilated to the 3x3 neighbourhood (its maximum there), as
            // Blender Cycles marks the neighbours of unconverged pixels unconverged
};

struct AdaptiveSampling {
  AdaptivePreset preset = AdaptivePreset::Display;
  AdaptiveScheme scheme = AdaptiveScheme::Batch;
  std::shared_ptr<const Criterion> criterion;
  // The sampler of the sample values, sized for max_spp; the image loop's threads clone it
  // directly rather than the adaptive sampler that forwards to it (one virtual call less per
  // dimension).
  std::shared_ptr<const Sampler> base;
  // Refine iff the criterion's value >= epsilon; unused when target_spp > 0.
  float epsilon = 0;
  // > 0: the average samples per pixel to reach (within +-2%) instead of a threshold.
  float target_spp = 0;
  int initial_samples = 8;  // batch and supersample: the first pass of every pixel
  int batch_samples = 8;    // batch: samples per refinement step
  // The most samples one pixel can get (tree: node_samples * 4^(max_depth - 1)).
  int max_spp = 512;
  int max_depth = 4;     // tree: levels 1 (the pixel) to max_depth
  int node_samples = 8;  // tree: N_s^r, a multiple of N_r = 4
};

}  // namespace entropic

// The image loops of the adaptive sampler (samplers/adaptive_sampling.h): how many samples each
// pixel gets under the batch (thesis ch. 6), tree (sec. 4.4) and supersample (sec. 4.3)
// schemes. Called by RayIntegrator::render() when the scene's sampler is adaptive.
//
// Where every pixel decides on its own samples alone (the thesis preset's batch scheme and
// the tree under a threshold) each pixel is refined to the end on one thread, the pixels in
// parallel. Otherwise (the batch scheme's display preset, the default, and cycles preset,
// which read the neighbours; any budget) there are no rounds: after the first pass each
// 16x16 tile gets its share of the budget and spends it on one thread, the next batch always
// to its pixel of highest ranking value (the tree: the next split to its highest leaf), the
// tiles in parallel; the budget is shared out in 8 phases, each from the values at its start
// (integrators/sample_budget.h), and a tile sees its neighbour tiles' pixels as they were
// then (the display preset's spreads, integrators/display_priority.h; the cycles preset's
// values). The supersample scheme's second pass is one parallel pass over the pixels. Either
// way the image is bitwise identical for any thread count. Every pixel sample index is traced
// at most once and in order, so the base sampler's values are those of a uniform render.
//
// Reconstruction: batch and supersample add their samples to the film through its pixel
// filter, like a uniform render (the thesis' box filter is PixelFilter "box" with radius 0.5).
// The tree divides the film filter's sample domain (the square that the filter maps onto its
// footprint, in parts of equal filter mass) and writes its own estimate as the pixel value:
// eq. 4.24's measure-weighted mean of its leaves, of the filter-weighted colours over that of
// the filter weights, so it converges to the film filter's value; with the box filter of
// radius 0.5 it is the thesis' area-weighted mean inside the pixel. maxcomponentvalue still
// clamps each sample.
//
// A target average (targetspp) is met by spending a global budget in priority order instead
// of searching for a threshold, a phase's part at a time. The batch scheme's tile share is
// what its pixels get where serving the highest value first would end (a value falls as
// n^-p, p the criterion's count_power(), 1 for the display priority), so the total is exact
// to the sample. The tree's phase splits the leaves with the highest values at its start, a
// tile as many as it holds of them (its own highest in turn), the whole image within 1.5
// nodesamples of the target (a split adds 3 nodesamples). Both are the thesis' rule "refine
// iff value >= epsilon" with the epsilon that spends the budget, found on the way instead of
// tuned by hand. The alternatives were rejected: bisection on epsilon rebuilds every tree (a
// full render) per step, and calibrating epsilon on a subset of pixels only estimates the
// final spp, so neither meets +-2% at the cost of one render. With a threshold the batch
// tiles give every pixel that the criterion asks to refine its next batch; the tree splits
// every leaf the criterion asks to, pixel by pixel. This is the per-pixel algorithm of the
// thesis.
//
// Extra film channels, only when the film writes maps (otherwise their statistics are not
// kept): "spp" (samples of the pixel), "contrast" (the batch scheme's ranking value of the
// pixel at the end; the tree's criterion value of the pixel, level 1, over all its samples;
// for supersample the first-pass contrast that shared the budget), "Qc" (colour quality, eq.
// 4.6 with the maps' weights 0.4, 0.3, 0.6) and "Qg" (geometry quality, eq. 4.10) over all
// the pixel's samples.
//
// Memory: batch and supersample keep one NodeSummary per pixel. The tree with a threshold
// keeps only the pixels being refined; with targetspp it keeps every sample of the image until
// the budget is spent, since any leaf may still be split in a later phase: an 8-byte record per
// sample (tree_sample.h), 16 bytes per leaf and 80 per pixel (about 2 and 1.3 bytes per sample
// at 60 spp), 8 bytes per sample more for a criterion that reads first-hit values, and a
// NodeSummary per pixel for the maps when the film writes them.
#pragma once

#include "integrators/ray_integrator.h"
#include "samplers/adaptive_sampling.h"

namespace entropic {

struct Scene;

RenderStats render_adaptive(const RayIntegrator& integrator, Scene& scene,
                            const AdaptiveSampling& settings, const RenderOptions& options);

}  // namespace entropic

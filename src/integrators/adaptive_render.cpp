#include "integrators/adaptive_render.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>

#include "core/progress.h"
#include "criteria/contrast.h"
#include "criteria/entropy.h"
#include "integrators/display_priority.h"
#include "integrators/sample_budget.h"
#include "integrators/tree_sample.h"
#include "integrators/grid_max.h"
#include "scene/scene.h"

namespace entropic {

namespace {

// Under a budget (and the batch scheme's neighbour-reading presets under a threshold) the
// image is refined in tiles of this many pixels squared...
constexpr int kTileSize = 16;
// ... in this many phases of a budget (the tiles' shares are set again at each phase).
constexpr int kPhases = 8;
// One criterion evaluation in this many is timed, for RenderStats::criterion_seconds.
constexpr unsigned kTimedEvaluation = 16;

// What the film gets for a sample: rejected radiance counts as black, as in uniform renders.
RGB film_value(const CriterionSample& s) {
  return is_valid_radiance(s.color) ? s.color : RGB(0);
}

// A leaf that may be split under a budget: its value, pixel and place in the pixel's leaves.
struct SplitCandidate {
  float value;
  int pixel, leaf;
};

// Highest value first, then image order: a total, thread-independent priority, so the chosen
// leaves do not depend on the order they were found in. A NaN value never asks for refinement
// under a threshold, so it comes last here.
bool higher(const SplitCandidate& a, const SplitCandidate& b) {
  auto key = [](float v) { return std::isnan(v) ? -kInfinity : v; };
  if (key(a.value) != key(b.value)) return key(a.value) > key(b.value);
  return a.pixel != b.pixel ? a.pixel < b.pixel : a.leaf < b.leaf;
}

struct PixelState {
  explicit PixelState(Quantities q) : summary(q) {}
  NodeSummary summary;
  int spp = 0;
  float value = 0;  // the criterion's value after the last samples
};

// A leaf of a pixel's entropy quadtree, in integer cells of a (2^max_depth)^2 grid. Its
// node_samples samples are those of the pixel's samples whose cells lie in it.
struct TreeLeaf {
  int x, y;   // cells
  int level;  // 1 = the pixel
  float value;  // the criterion's, above the deepest level
};

// The first-hit values of a sample, kept only for a criterion that reads them (ec and pv
// with delta < 1).
struct TreeHit {
  float geometry, depth;
};

struct PixelTree {
  std::vector<TreeSample> samples;  // by sample index
  std::vector<TreeHit> hits;        // by sample index, or empty
  std::vector<TreeLeaf> leaves;
  // With maps only: every sample, at full precision (328 bytes, 5.5 a sample at 60 spp).
  std::unique_ptr<NodeSummary> all;
};

// The Morton (z-order) code of a cell of the pixel's grid: x's and y's 8 bits interleaved.
int morton(int x, int y) {
  auto spread = [](unsigned v) {
    v = (v | (v << 4)) & 0x0f0fu;
    v = (v | (v << 2)) & 0x3333u;
    return (v | (v << 1)) & 0x5555u;
  };
  return int(spread(unsigned(x)) | (spread(unsigned(y)) << 1));
}

// A pixel tree's samples grouped by leaf, each leaf's in index order (finish_tree sums them
// so). A quadtree's leaves cover aligned runs of the cells' Morton codes, so a table of the
// pixel's squares at its deepest leaf's level, each holding the leaf it lies in, gives a
// sample's leaf by one lookup of its code's top bits: 4^(level - 1) entries, at most 64 with
// maxdepth 4, where a search among the leaves cost a sort and a binary search per sample.
class LeafGroups {
 public:
  void group(const PixelTree& tree, int max_depth);
  // The samples of leaf l, by index.
  const int* begin(int l) const { return order_.data() + first_[size_t(l)]; }
  const int* end(int l) const { return order_.data() + first_[size_t(l) + 1]; }

 private:
  std::vector<uint16_t> table_;  // the leaf of each square (maxdepth 8: at most 4^7 leaves)
  std::vector<int> leaf_, order_, first_, next_;  // by sample, grouped, by leaf
};

void LeafGroups::group(const PixelTree& tree, int max_depth) {
  const int leaves = int(tree.leaves.size()), n = int(tree.samples.size());
  int deepest = 1;
  for (const TreeLeaf& leaf : tree.leaves) deepest = std::max(deepest, leaf.level);
  // A cell's code without the bits below a square of the deepest level.
  const int drop = 2 * (max_depth - deepest + 1);
  table_.resize(size_t(1) << (2 * (deepest - 1)));
  for (int l = 0; l < leaves; ++l) {
    const TreeLeaf& leaf = tree.leaves[size_t(l)];
    std::fill_n(table_.begin() + (morton(leaf.x, leaf.y) >> drop),
                size_t(1) << (2 * (deepest - leaf.level)), uint16_t(l));
  }
  leaf_.resize(size_t(n));
  first_.assign(size_t(leaves) + 1, 0);
  for (int k = 0; k < n; ++k) {
    const TreeSample& t = tree.samples[size_t(k)];
    leaf_[size_t(k)] = table_[size_t(morton(t.cell_x, t.cell_y) >> drop)];
    ++first_[size_t(leaf_[size_t(k)]) + 1];
  }
  for (int l = 0; l < leaves; ++l) first_[size_t(l) + 1] += first_[size_t(l)];
  order_.resize(size_t(n));
  next_.assign(first_.begin(), first_.end() - 1);
  for (int k = 0; k < n; ++k) order_[size_t(next_[size_t(leaf_[size_t(k)])]++)] = k;
}

struct Worker {
  std::unique_ptr<Sampler> sampler;
  ScratchBuffer scratch;
  RayCounters counters;
  uint64_t rejected = 0;
  double criterion_seconds = 0;
  double pixel_seconds = 0;
  unsigned evaluations = 0;
  std::vector<int> inside[4];  // tree: the samples of a leaf being split in its quadrants
  LeafGroups groups;           // tree: the samples of the pixel being finished, by leaf
  GridMax rank;              // batch: the ranking values of the tile being refined
  std::vector<SplitCandidate> splits;  // tree: the leaves of the tile being refined
};

class AdaptiveRenderer {
 public:
  AdaptiveRenderer(const RayIntegrator& integrator, Scene& scene, const AdaptiveSampling& s,
                   const RenderOptions& options)
      : integrator_(integrator),
        scene_(scene),
        film_(*scene.film),
        s_(s),
        bounds_(film_.pixel_bounds()),
        width_(bounds_.width()),
        height_(bounds_.height()),
        pixel_count_(int(bounds_.area())),
        maps_(film_.settings().write_maps),
        display_(s.preset == AdaptivePreset::Display && s.scheme == AdaptiveScheme::Batch),
        dilate_(s.preset == AdaptivePreset::Cycles && s.scheme == AdaptiveScheme::Batch),
        quantities_(s.criterion->quantities() |
                    (maps_ ? kChannelStats | kGeometryStats : kNoQuantities) |
                    (display_ ? kLuminanceMoments : kNoQuantities)),
        reads_first_hit_(quantities_ & (kGeometryStats | kDepthRange)),
        workers_([&] {
          Worker w;
          w.sampler = s.base->clone();
          return w;
        }),
        progress_(budget(), "render", options.quiet, options.progress) {}

  RenderStats run();

 private:
  long long budget() const {
    if (s_.target_spp > 0) return std::llround(double(s_.target_spp) * pixel_count_);
    return (long long)pixel_count_ * s_.max_spp;
  }
  Point2i pixel_of(int i) const { return {bounds_.min.x + i % width_, bounds_.min.y + i / width_}; }
  std::vector<int> all_pixels() const {
    std::vector<int> all(static_cast<size_t>(pixel_count_));
    for (int i = 0; i < pixel_count_; ++i) all[size_t(i)] = i;
    return all;
  }

  // Times one evaluation in kTimedEvaluation (counted for all of them): reading the clock
  // twice per batch cost more than most criteria.
  float evaluate(Worker& w, const NodeSummary& summary, int level) const {
    if (w.evaluations++ % kTimedEvaluation != 0)
      return s_.criterion->evaluate(summary, node_info(summary, level));
    auto start = std::chrono::steady_clock::now();
    float v = s_.criterion->evaluate(summary, node_info(summary, level));
    w.criterion_seconds += kTimedEvaluation * std::chrono::duration<double>(
                                                  std::chrono::steady_clock::now() - start)
                                                  .count();
    return v;
  }
  // Traces the camera ray through `p_film` for the sampler's current pixel sample.
  CriterionSample shade(Worker& w, Point2 p_film) const;
  // Adds `count` filtered samples to pixel `i` (batch, supersample) and re-evaluates it.
  void add_samples(Worker& w, int i, int count);
  // Runs `f(worker, item)` for every item, in parallel, in chunks of at most `grain` items.
  template <typename F>
  void parallel(const std::vector<int>& items, F f, size_t grain = 16);

  void first_pass();
  template <typename F>
  void finish_summaries(F contrast);
  // Under the thesis preset with a threshold every pixel is refined on its own; otherwise
  // tiles of kTileSize^2 pixels are refined on their own, in parallel (run_tiles).
  void run_batch();
  void run_batch_threshold();
  struct Tile {
    int x0, y0, x1, y1;  // pixel indices in the image, x1 and y1 excluded
  };
  std::vector<Tile> tiles() const;
  int tile_of(int i) const {
    const int columns = (width_ + kTileSize - 1) / kTileSize;
    return (i / width_) / kTileSize * columns + (i % width_) / kTileSize;
  }
  // Runs `f(worker, tile, share)` for every tile of a phase, in parallel.
  template <typename F>
  void parallel_tiles(const std::vector<int>& shares, F f);
  // The preset's ranking value of pixel (x, y) while its tile is refined: the display
  // priority, the cycles preset's dilated value (neighbours in other tiles with their spreads
  // at the phase's start, frozen_) or the criterion's value.
  float rank(int x, int y) const;
  // The power of n that the ranking value falls with at a fixed spread.
  float rank_power() const { return display_ ? 1.0f : s_.criterion->count_power(); }
  // Each tile's share of the samples that bring the image's total to `total`.
  std::vector<int> tile_shares(const std::vector<Tile>& tiles, const std::vector<float>& values,
                               long long total) const;
  // Gives `share` samples (or, with a threshold, as many as the criterion asks for) to the
  // tile's pixels, the next batch always to the one of highest priority.
  void refine_tile(Worker& w, const Tile& t, long long share, std::vector<float>& values);
  void run_tiles();
  void run_supersample();
  void run_tree();         // threshold: each pixel's tree on its own
  void run_tree_budget();  // targetspp: the image's leaves by tiles, in phases
  // Splits as many leaves of a tile's trees as `seeds` holds, the next always the
  // highest-valued one; `seeds` are the tile's highest-valued leaves, as many.
  void split_tile(Worker& w, std::span<const SplitCandidate> seeds,
                  std::vector<PixelTree>& trees);
  int node_size(int level) const { return (1 << s_.max_depth) >> (level - 1); }  // cells
  // Fills a new node with N_s^r samples (`inside`, those of its parent inside it by index,
  // count) and evaluates it.
  void fill_node(Worker& w, Point2i pixel, PixelTree& tree, TreeLeaf& leaf,
                 const std::vector<int>& inside);
  // Sample k of the tree as the criteria see it.
  CriterionSample tree_sample(const PixelTree& tree, size_t k) const;
  void plant_tree(Worker& w, Point2i pixel, PixelTree& tree);  // the root leaf only
  // Splits leaf `l` into its quadrants: the first child replaces it, the others are appended.
  void split_leaf(Worker& w, Point2i pixel, PixelTree& tree, size_t l);
  void grow_tree(Worker& w, Point2i pixel, PixelTree& tree);  // threshold
  // Writes the tree's estimate (eq. 4.24) and maps as pixel `i`.
  void finish_tree(Worker& w, int i, const PixelTree& tree);
  void write_maps(Point2i pixel, const NodeSummary& summary, int spp, float contrast);

  const RayIntegrator& integrator_;
  Scene& scene_;
  Film& film_;
  const AdaptiveSampling& s_;
  const Bounds2i bounds_;
  const int width_, height_, pixel_count_;
  const bool maps_;     // the film writes the maps: keep the statistics they need
  const bool display_;  // rank by DisplayPriority instead of the criterion's value
  const bool dilate_;   // rank by the largest criterion value in the 3x3 neighbourhood
  const Quantities quantities_;
  const bool reads_first_hit_;  // the summaries read the geometry factor or the depth
  tbb::enumerable_thread_specific<Worker> workers_;
  ProgressReporter progress_;
  std::vector<int> spp_;  // per pixel
  std::vector<PixelState> states_;  // batch, supersample
  std::unique_ptr<DisplayPriority> priority_;  // display_ only
  // dilate_ only: every pixel's spread (its value times n^p), and the spreads at the phase's
  // start.
  std::vector<float> spread_, frozen_;
};

CriterionSample AdaptiveRenderer::shade(Worker& w, Point2 p_film) const {
  Sampler& sampler = *w.sampler;
  CameraSample cs{p_film, sampler.get_2d()};
  if (scene_.animated) cs.time = sampler.get_1d();
  CriterionSample s;
  s.color = RGB(0);
  FirstHit hit;
  if (auto ray = scene_.camera->generate_ray(cs))
    s.color = ray->weight * integrator_.Li(scene_, ray->ray, sampler, w.scratch, w.counters,
                                           reads_first_hit_ ? &hit : nullptr);
  w.scratch.reset();
  if (!is_valid_radiance(s.color)) ++w.rejected;  // the summaries drop it, the film gets black
  s.depth = hit.distance;
  s.geometry = hit.distance < kInfinity ? hit.cos_theta / (hit.distance * hit.distance) : 0;
  return s;
}

template <typename F>
void AdaptiveRenderer::parallel(const std::vector<int>& items, F f, size_t grain) {
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, items.size(), grain),
      [&](const tbb::blocked_range<size_t>& r) {
        Worker& w = workers_.local();
        auto start = std::chrono::steady_clock::now();
        for (size_t k = r.begin(); k != r.end(); ++k) f(w, items[k]);
        w.pixel_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      },
      tbb::simple_partitioner());
}

template <typename F>
void AdaptiveRenderer::parallel_tiles(const std::vector<int>& shares, F f) {
  // The largest shares first, so that the last tiles to finish are short ones.
  std::vector<int> order(shares.size());
  for (size_t k = 0; k < shares.size(); ++k) order[k] = int(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return shares[size_t(a)] > shares[size_t(b)]; });
  parallel(order, [&](Worker& w, int t) { f(w, t, shares[size_t(t)]); }, 1);
}

void AdaptiveRenderer::write_maps(Point2i pixel, const NodeSummary& summary, int spp,
                                  float contrast) {
  if (!maps_) return;
  film_.set_channel(pixel, 0, float(spp));
  film_.set_channel(pixel, 1, contrast);
  film_.set_channel(pixel, 2, float(colour_quality(summary.channels(), kMitchellWeights)));
  film_.set_channel(pixel, 3, float(quality(summary.geometry())));
}

// ---- batch and supersample ---------------------------------------------------------------

void AdaptiveRenderer::add_samples(Worker& w, int i, int count) {
  PixelState& st = states_[size_t(i)];
  const Point2i pixel = pixel_of(i);
  Sampler& sampler = *w.sampler;
  for (int k = 0; k < count; ++k) {
    // The same dimensions in the same order as the uniform loop of RayIntegrator::render().
    sampler.start_pixel_sample(pixel, st.spp++);
    FilterSample fs = film_.filter().sample(sampler.get_pixel_2d());
    CriterionSample cs = shade(w, Point2(pixel.x + 0.5f + fs.p.x, pixel.y + 0.5f + fs.p.y));
    film_.add_sample(pixel, film_value(cs), fs.weight);
    st.summary.add(cs);
  }
  st.value = evaluate(w, st.summary, 1);
  if (display_) priority_->record(i, st.value, st.spp, st.summary.luminance());
  if (dilate_) {
    const float v = std::isnan(st.value) ? 0.0f : st.value;  // ranks last, as with a threshold
    spread_[size_t(i)] = v * float(count_factor(st.spp, rank_power()));
  }
  progress_.update(count);
}

void AdaptiveRenderer::first_pass() {
  states_.assign(size_t(pixel_count_), PixelState(quantities_));
  if (dilate_) spread_.assign(size_t(pixel_count_), 0);
  parallel(all_pixels(), [&](Worker& w, int i) { add_samples(w, i, s_.initial_samples); });
}

void AdaptiveRenderer::run_batch_threshold() {
  // Each pixel asks on its own samples alone: no rounds, each pixel refined to the end on one
  // thread (its samples are those that rounds over the image would give it).
  states_.assign(size_t(pixel_count_), PixelState(quantities_));
  parallel(all_pixels(), [&](Worker& w, int i) {
    const PixelState& st = states_[size_t(i)];
    add_samples(w, i, s_.initial_samples);
    while (st.value >= s_.epsilon && st.spp < s_.max_spp)
      add_samples(w, i, std::min(s_.batch_samples, s_.max_spp - st.spp));
  });
  finish_summaries([&](int i) { return states_[size_t(i)].value; });
}

void AdaptiveRenderer::run_batch() {
  if (!(s_.target_spp > 0) && !dilate_ && !display_) return run_batch_threshold();
  run_tiles();
}

std::vector<AdaptiveRenderer::Tile> AdaptiveRenderer::tiles() const {
  std::vector<Tile> tiles;
  for (int y = 0; y < height_; y += kTileSize)
    for (int x = 0; x < width_; x += kTileSize)
      tiles.push_back({x, y, std::min(x + kTileSize, width_), std::min(y + kTileSize, height_)});
  return tiles;
}

std::vector<int> AdaptiveRenderer::tile_shares(const std::vector<Tile>& tiles,
                                               const std::vector<float>& values,
                                               long long total) const {
  // A pixel's spread is its ranking value times n^p (for the display priority its pooled
  // spread); serving the highest value first ends near n = clamp((spread / lambda)^(1/p),
  // n now, maxspp), the thesis' "refine while value >= lambda" with the lambda that spends the
  // total, and a tile's share is what its pixels get there (a tile's sum of 256 counts varies
  // much less than one pixel's).
  const float power = rank_power();
  std::vector<float> spread(static_cast<size_t>(pixel_count_));
  std::vector<int> have(static_cast<size_t>(pixel_count_));
  for (int i = 0; i < pixel_count_; ++i) {
    have[size_t(i)] = states_[size_t(i)].spp;
    spread[size_t(i)] = values[size_t(i)] * float(count_factor(have[size_t(i)], power));
  }
  const std::vector<double> counts =
      equal_priority_counts(spread, have, s_.max_spp, total, power);
  std::vector<double> weights;
  std::vector<int> caps;
  long long spent = 0;
  for (const Tile& t : tiles) {
    double weight = 0;
    int cap = 0;
    for (int y = t.y0; y < t.y1; ++y)
      for (int x = t.x0; x < t.x1; ++x) {
        const int i = y * width_ + x;
        weight += counts[size_t(i)] - have[size_t(i)];
        cap += s_.max_spp - have[size_t(i)];
        spent += have[size_t(i)];
      }
    weights.push_back(weight);
    caps.push_back(cap);
  }
  return proportional_shares(weights, total - spent, caps);
}

void AdaptiveRenderer::refine_tile(Worker& w, const Tile& t, long long share,
                                   std::vector<float>& values) {
  const bool budgeted = s_.target_spp > 0;
  // The tile's ranking values, row by row, -1 for a pixel that may not get more samples
  // (at maxspp, or below the threshold), kept by rows (a scan of all 256 per batch was 3%
  // of a render).
  const int tw = t.x1 - t.x0;
  GridMax& grid = w.rank;
  grid.reset(tw, t.y1 - t.y0);
  auto update = [&](int x, int y) {
    const int i = y * width_ + x;
    const PixelState& st = states_[size_t(i)];
    float& v = values[size_t(i)];
    v = rank(x, y);
    const bool open = st.spp < s_.max_spp && (budgeted || v >= s_.epsilon);
    grid.set(x - t.x0, y - t.y0, open ? v : -1);
  };
  for (int y = t.y0; y < t.y1; ++y)
    for (int x = t.x0; x < t.x1; ++x) update(x, y);
  while (!budgeted || share > 0) {
    // The highest priority, the first in raster order among equals.
    const GridMax::Best best = grid.best();
    if (best.value < 0) break;
    const int k = best.index;
    const int x = t.x0 + k % tw, y = t.y0 + k / tw, i = y * width_ + x;
    int n = std::min(s_.batch_samples, s_.max_spp - states_[size_t(i)].spp);
    if (budgeted) n = int(std::min<long long>(n, share));
    add_samples(w, i, n);
    share -= n;
    // Its new samples change its own value and (display, cycles) its neighbours' in the tile.
    for_neighbourhood_xy(width_, height_, x, y, [&](int nx, int ny) {
      if (nx >= t.x0 && nx < t.x1 && ny >= t.y0 && ny < t.y1) update(nx, ny);
    });
  }
}

float AdaptiveRenderer::rank(int x, int y) const {
  const int i = y * width_ + x;
  const PixelState& st = states_[size_t(i)];
  if (display_) return priority_->priority(i, st.spp);
  // A NaN value (a criterion undefined on these samples) ranks last, as it never asks for
  // refinement under a threshold.
  if (!dilate_) return std::isnan(st.value) ? 0.0f : st.value;
  // The largest spread of the neighbourhood over the pixel's own n^p: Cycles' dilated value
  // where the neighbours have as many samples as the pixel (as in its rounds), and a value
  // that falls with the pixel's own samples, so that a pixel refined for a neighbour's sake
  // does not keep the first place while that neighbour waits.
  const int tx = x - x % kTileSize, ty = y - y % kTileSize;
  float spread = 0;
  for_neighbourhood_xy(width_, height_, x, y, [&](int nx, int ny) {
    const size_t j = size_t(ny) * size_t(width_) + size_t(nx);
    const bool own_tile = nx >= tx && nx < tx + kTileSize && ny >= ty && ny < ty + kTileSize;
    spread = std::max(spread, own_tile ? spread_[j] : frozen_[j]);
  });
  return spread / float(count_factor(st.spp, rank_power()));
}

void AdaptiveRenderer::run_tiles() {
  first_pass();
  std::vector<float> values(static_cast<size_t>(pixel_count_));  // the ranking values
  const std::vector<Tile> all = tiles();
  const bool budgeted = s_.target_spp > 0;
  const long long first = (long long)pixel_count_ * s_.initial_samples, total = budget();
  // A budget is spent in phases, each tile's share of a phase from the spreads at its start:
  // shares fixed from the first pass alone lost 2-3% RMSEa against the global order.
  const int phases = budgeted ? kPhases : 1;
  for (int phase = 1; phase <= phases; ++phase) {
    // A tile sees its neighbour tiles' pixels as they are now, whatever the others do next.
    if (display_) priority_->freeze();
    if (dilate_) frozen_ = spread_;
    for (int i = 0; i < pixel_count_; ++i) values[size_t(i)] = rank(i % width_, i / width_);
    const std::vector<int> shares =
        budgeted ? tile_shares(all, values, first + (total - first) * phase / phases)
                 : std::vector<int>(all.size(), 0);
    parallel_tiles(shares, [&](Worker& w, int t, int share) {
      refine_tile(w, all[size_t(t)], share, values);
    });
  }
  finish_summaries([&](int i) { return values[size_t(i)]; });
}

void AdaptiveRenderer::run_supersample() {
  first_pass();
  std::vector<float> contrast(static_cast<size_t>(pixel_count_));
  for (int i = 0; i < pixel_count_; ++i) contrast[size_t(i)] = states_[size_t(i)].value;
  const long long extra = budget() - (long long)pixel_count_ * s_.initial_samples;
  std::vector<int> counts = proportional_shares(
      std::vector<double>(contrast.begin(), contrast.end()), extra,
      std::vector<int>(contrast.size(), s_.max_spp - s_.initial_samples));
  std::vector<int> round;
  for (int i = 0; i < pixel_count_; ++i)
    if (counts[size_t(i)] > 0) round.push_back(i);
  parallel(round, [&](Worker& w, int i) { add_samples(w, i, counts[size_t(i)]); });
  finish_summaries([&](int i) { return contrast[size_t(i)]; });
}

template <typename F>
void AdaptiveRenderer::finish_summaries(F contrast) {
  for (int i = 0; i < pixel_count_; ++i) {
    const PixelState& st = states_[size_t(i)];
    spp_[size_t(i)] = st.spp;
    write_maps(pixel_of(i), st.summary, st.spp, contrast(i));
  }
}

// ---- tree --------------------------------------------------------------------------------

// The quadrant (0-3, x then y) of the node at (nx, ny) with `half` cells a side that holds
// the sample's cell.
int quadrant(const TreeSample& s, int nx, int ny, int half) {
  return (s.cell_x >= nx + half) + 2 * (s.cell_y >= ny + half);
}

// Whether the sample's cell lies in the node of `size` cells at (nx, ny).
bool in_node(const TreeSample& s, int nx, int ny, int size) {
  return s.cell_x >= nx && s.cell_x < nx + size && s.cell_y >= ny && s.cell_y < ny + size;
}

CriterionSample AdaptiveRenderer::tree_sample(const PixelTree& tree, size_t k) const {
  CriterionSample cs;
  cs.color = tree.samples[k].color();
  if (!tree.hits.empty()) cs.geometry = tree.hits[k].geometry, cs.depth = tree.hits[k].depth;
  return cs;
}

void AdaptiveRenderer::fill_node(Worker& w, Point2i pixel, PixelTree& tree, TreeLeaf& leaf,
                                 const std::vector<int>& inside) {
  // N_s^r / 4 samples in each quadrant: the parent's samples there count, new ones fill the
  // rest.
  const int per_quadrant = s_.node_samples / 4, half = node_size(leaf.level) / 2;
  const float grid = float(1 << s_.max_depth);
  int have[4] = {0, 0, 0, 0};
  for (int k : inside) ++have[quadrant(tree.samples[size_t(k)], leaf.x, leaf.y, half)];
  const int first = int(tree.samples.size());
  Sampler& sampler = *w.sampler;
  const bool keep_hits = s_.criterion->quantities() & (kGeometryStats | kDepthRange);
  for (int q = 0; q < 4; ++q) {
    const int qx = leaf.x + (q & 1) * half, qy = leaf.y + (q >> 1) * half;
    for (int k = have[q]; k < per_quadrant; ++k) {
      sampler.start_pixel_sample(pixel, int(tree.samples.size()));
      Point2 u = sampler.get_pixel_2d();
      Point2 p(qx + u.x * half, qy + u.y * half);  // in cells
      // The tree divides the film filter's sample domain: its quadrants are parts of the
      // filter's footprint of equal filter mass (for the box filter, of the pixel's area).
      FilterSample fs = film_.filter().sample(Point2(p.x / grid, p.y / grid));
      const CriterionSample cs =
          shade(w, Point2(pixel.x + 0.5f + fs.p.x, pixel.y + 0.5f + fs.p.y));
      tree.samples.push_back(TreeSample::of(cs.color, std::min(int(p.x), qx + half - 1),
                                            std::min(int(p.y), qy + half - 1), fs.weight));
      if (keep_hits) tree.hits.push_back({cs.geometry, cs.depth});
      if (tree.all) tree.all->add(cs);
    }
  }
  const int traced = int(tree.samples.size()) - first;
  progress_.update(traced);
  // A leaf at the deepest level is never split, so its value is never read.
  if (leaf.level >= s_.max_depth) return;
  // In index order, as a scan of the pixel's samples would add them: the parent's, then the
  // new ones.
  NodeSummary summary(s_.criterion->quantities());
  for (int k : inside) summary.add(tree_sample(tree, size_t(k)));
  for (size_t k = size_t(first); k < tree.samples.size(); ++k) summary.add(tree_sample(tree, k));
  leaf.value = evaluate(w, summary, leaf.level);
}

void AdaptiveRenderer::plant_tree(Worker& w, Point2i pixel, PixelTree& tree) {
  tree.samples.clear();
  tree.hits.clear();
  tree.leaves.clear();
  tree.samples.reserve(size_t(s_.node_samples));  // the root's, at once
  if (maps_) tree.all = std::make_unique<NodeSummary>(quantities_);
  TreeLeaf root{0, 0, 1, 0};
  w.inside[0].clear();
  fill_node(w, pixel, tree, root, w.inside[0]);
  tree.leaves.push_back(root);
}

void AdaptiveRenderer::split_leaf(Worker& w, Point2i pixel, PixelTree& tree, size_t l) {
  const TreeLeaf parent = tree.leaves[l];
  const int size = node_size(parent.level), half = size / 2;
  // One scan of the pixel's samples (at most maxspp cells of two bytes) finds the parent's
  // samples in each quadrant: an index list kept per node cost more memory than the samples.
  for (std::vector<int>& in : w.inside) in.clear();
  for (size_t k = 0; k < tree.samples.size(); ++k) {
    const TreeSample& t = tree.samples[k];
    if (in_node(t, parent.x, parent.y, size))
      w.inside[quadrant(t, parent.x, parent.y, half)].push_back(int(k));
  }
  for (int q = 0; q < 4; ++q) {
    TreeLeaf child{parent.x + (q & 1) * half, parent.y + (q >> 1) * half, parent.level + 1, 0};
    fill_node(w, pixel, tree, child, w.inside[q]);
    if (q == 0)
      tree.leaves[l] = child;
    else
      tree.leaves.push_back(child);
  }
}

void AdaptiveRenderer::grow_tree(Worker& w, Point2i pixel, PixelTree& tree) {
  plant_tree(w, pixel, tree);
  // Split every leaf the criterion asks to; the first child takes its parent's place and is
  // visited next (l stays), the others are appended and visited in turn.
  for (size_t l = 0; l < tree.leaves.size();) {
    const TreeLeaf& leaf = tree.leaves[l];
    if (leaf.level >= s_.max_depth || !(leaf.value >= s_.epsilon))
      ++l;
    else
      split_leaf(w, pixel, tree, l);
  }
}

void AdaptiveRenderer::finish_tree(Worker& w, int i, const PixelTree& tree) {
  const Point2i pixel = pixel_of(i);
  const int n = int(tree.samples.size());
  // Eq. 4.24 over the filter's sample domain: a leaf is the mean of its (equal-measure strata)
  // samples; a node the mean of its children, so the pixel is the measure-weighted sum of its
  // leaves, of the weighted colours over that of the weights (the film's own ratio; with the
  // box filter every weight is 1 and this is the thesis' pixel mean). A sample weighs the sign
  // of its film-filter weight only: its film position was drawn from the filter's tabulated
  // |f| (filters/filter_sampler.h), so the pixel is filtered by that table with f's signs, a
  // step function of 32 steps per unit of radius whose mass on either side of an edge is the
  // Gaussian's within 1e-4, instead of tracing every weight again at the end (4% of the
  // render) or keeping it (4 bytes a sample more).
  w.groups.group(tree, s_.max_depth);
  RGB sum(0);
  double weight_sum = 0;
  for (int l = 0; l < int(tree.leaves.size()); ++l) {
    const float measure = 1.0f / float(1 << (2 * (tree.leaves[size_t(l)].level - 1)));
    for (const int* k = w.groups.begin(l); k != w.groups.end(l); ++k) {
      const RGB c = tree.samples[size_t(*k)].color();
      const RGB film = is_valid_radiance(c) ? c : RGB(0);
      const float weight = tree.samples[size_t(*k)].weight();
      sum += film_.clamp_sample(film) * (weight * measure);
      weight_sum += double(weight) * measure;
    }
  }
  const RGB value = weight_sum != 0 ? sum / float(weight_sum) : RGB(0);
  film_.set_pixel(pixel, value, n);
  spp_[size_t(i)] = n;
  if (tree.all) write_maps(pixel, *tree.all, n, evaluate(w, *tree.all, 1));
}

void AdaptiveRenderer::run_tree() {
  tbb::enumerable_thread_specific<PixelTree> trees;
  parallel(all_pixels(), [&](Worker& w, int i) {
    PixelTree& tree = trees.local();
    grow_tree(w, pixel_of(i), tree);
    finish_tree(w, i, tree);
  });
}

void AdaptiveRenderer::split_tile(Worker& w, std::span<const SplitCandidate> seeds,
                                  std::vector<PixelTree>& trees) {
  // A heap of the candidates, the highest on top. The tile's other leaves need not be in it:
  // each split takes the highest, so a leaf below the tile's first seeds.size() never comes up
  // in seeds.size() splits, whatever the children.
  std::vector<SplitCandidate>& heap = w.splits;
  heap.assign(seeds.begin(), seeds.end());
  auto lower = [](const SplitCandidate& a, const SplitCandidate& b) { return higher(b, a); };
  auto push = [&](int i, size_t l) {
    const TreeLeaf& leaf = trees[size_t(i)].leaves[l];
    if (leaf.level >= s_.max_depth) return;
    heap.push_back({leaf.value, i, int(l)});
    std::push_heap(heap.begin(), heap.end(), lower);
  };
  // Built at once: the order is total, so the leaves come off in the same order whatever the
  // heap's layout.
  std::make_heap(heap.begin(), heap.end(), lower);
  for (size_t share = seeds.size(); share > 0; --share) {
    std::pop_heap(heap.begin(), heap.end(), lower);
    const SplitCandidate split = heap.back();
    heap.pop_back();
    PixelTree& tree = trees[size_t(split.pixel)];
    const size_t before = tree.leaves.size();
    split_leaf(w, pixel_of(split.pixel), tree, size_t(split.leaf));
    // The first child took its parent's place; the others were appended.
    push(split.pixel, size_t(split.leaf));
    for (size_t l = before; l < tree.leaves.size(); ++l) push(split.pixel, l);
  }
}

void AdaptiveRenderer::run_tree_budget() {
  std::vector<PixelTree> trees(static_cast<size_t>(pixel_count_));
  const std::vector<int> all = all_pixels();
  parallel(all, [&](Worker& w, int i) { plant_tree(w, pixel_of(i), trees[size_t(i)]); });
  // Every split turns one leaf of N_s^r samples into four, keeping the parent's samples: the
  // nearest whole number of splits to the budget ends within 1.5 N_s^r samples of it over
  // the whole image.
  const long long split_cost = 3LL * s_.node_samples;
  const long long splits = std::max(
      0LL, std::llround(double(budget() - (long long)pixel_count_ * s_.node_samples) /
                        double(split_cost)));
  const size_t tiles_count = tiles().size();
  std::vector<SplitCandidate> candidates, by_tile;
  long long done = 0;
  for (int phase = 1; phase <= kPhases; ++phase) {
    // The phase's splits go to the highest-valued leaves of the image at its start (the
    // thesis' "split iff value >= epsilon" with the epsilon that spends them); each tile's
    // share is how many of them it holds, and it splits its own highest leaves in turn.
    candidates.clear();
    for (int i = 0; i < pixel_count_; ++i) {
      const std::vector<TreeLeaf>& leaves = trees[size_t(i)].leaves;
      for (size_t l = 0; l < leaves.size(); ++l)
        if (leaves[l].level < s_.max_depth) candidates.push_back({leaves[l].value, i, int(l)});
    }
    const size_t k = size_t(std::min<long long>(splits * phase / kPhases - done,
                                                (long long)candidates.size()));
    std::nth_element(candidates.begin(), candidates.begin() + long(k), candidates.end(), higher);
    // The phase's candidates by tile (a counting sort): a tile's are its highest leaves.
    std::vector<int> shares(tiles_count, 0);
    for (size_t c = 0; c < k; ++c) ++shares[size_t(tile_of(candidates[c].pixel))];
    std::vector<size_t> first(tiles_count + 1, 0);
    for (size_t t = 0; t < tiles_count; ++t) first[t + 1] = first[t] + size_t(shares[t]);
    by_tile.resize(k);
    std::vector<size_t> next(first.begin(), first.end() - 1);
    for (size_t c = 0; c < k; ++c)
      by_tile[next[size_t(tile_of(candidates[c].pixel))]++] = candidates[c];
    done += (long long)k;
    parallel_tiles(shares, [&](Worker& w, int t, int share) {
      split_tile(w, std::span(by_tile).subspan(first[size_t(t)], size_t(share)), trees);
    });
  }
  parallel(all, [&](Worker& w, int i) {
    finish_tree(w, i, trees[size_t(i)]);
    trees[size_t(i)] = PixelTree();  // free the samples early
  });
}

RenderStats AdaptiveRenderer::run() {
  if (maps_) film_.add_channels({"spp", "contrast", "Qc", "Qg"});
  if (display_)
    priority_ = std::make_unique<DisplayPriority>(width_, height_, film_.settings().scale,
                                                  s_.criterion->count_power(), kTileSize);
  spp_.assign(size_t(pixel_count_), 0);
  switch (s_.scheme) {
    case AdaptiveScheme::Batch: run_batch(); break;
    case AdaptiveScheme::Supersample: run_supersample(); break;
    case AdaptiveScheme::Tree: s_.target_spp > 0 ? run_tree_budget() : run_tree(); break;
  }
  progress_.done();

  RenderStats stats;
  stats.seconds = progress_.elapsed_seconds();
  stats.min_spp = uint64_t(*std::min_element(spp_.begin(), spp_.end()));
  stats.max_spp = uint64_t(*std::max_element(spp_.begin(), spp_.end()));
  for (int n : spp_) stats.camera_samples += uint64_t(n);
  stats.avg_spp = double(stats.camera_samples) / pixel_count_;
  for (const Worker& w : workers_) {
    stats.rays += w.counters.rays;
    stats.shadow_rays += w.counters.shadow_rays;
    stats.rejected_samples += w.rejected;
    stats.criterion_seconds += w.criterion_seconds;
    stats.pixel_seconds += w.pixel_seconds;
  }
  return stats;
}

}  // namespace

RenderStats render_adaptive(const RayIntegrator& integrator, Scene& scene,
                            const AdaptiveSampling& settings, const RenderOptions& options) {
  return AdaptiveRenderer(integrator, scene, settings, options).run();
}

}  // namespace entropic

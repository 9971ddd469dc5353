// Hierarchical Monte Carlo radiosity (Bekaert, Neumann, Neumann, Sbert and Willems 1998), the
// thesis' set-up (§2.4.3, §5.3.2): stochastic Jacobi iterations shoot each leaf's unshot power
// with rays in proportion to it; where a ray lands, the receiver's quadtree is descended
// until the oracle accepts the (receiver, source) pair, and the power is deposited at that
// level; push-pull then makes leaves and ancestors consistent.
//
// Each iteration runs in three deterministic passes, so that any number of threads gives the
// same bits:
//  1. shoot: ray r of iteration k draws from its own counter-based stream (seed, k, r) and
//     its source by stratified sampling of the cumulative unshot power;
//  2. refine: the hits are sorted into the hierarchy best-first. A hit's value at level l is
//     m_l = min over levels <= l of rho_i tau_ij B_j (it goes below level l only if every
//     ancestor refused), a node's priority is the largest m of its hits, and nodes are split
//     in decreasing priority until it falls below epsilon or (targetelements) the iteration's
//     share of the leaf budget is used; the priority of the last split is the epsilon used.
//     Kernels are pure functions of the element pair (their random points are seeded by the
//     elements' keys), evaluated in parallel for a batch of nodes at a time; nodes are split
//     in a serial, ordered step;
//  3. deposit each hit's power at the first level whose value is below epsilon (in hit order,
//     serially), then push-pull.
// Sources shoot from the leaves of the previous iteration's mesh.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/progress.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "radiosity/form_factor.h"
#include "radiosity/solver.h"

namespace entropic {

namespace {

constexpr float kNoValue = -kInfinity;

struct Hit {
  int node = -1;  // the deepest node the hit has reached (a patch root at first)
  float a = 0, b = 0;  // its coordinates in that node
  int source = -1;     // the shooting element
  RGB power;           // incident power the ray carries
  std::array<float, kMaxElementLevel + 1> value;  // m_l at each level reached
};

struct Source {
  int element;
  RGB unshot;  // its Delta B when shooting started
  double power;  // scalar_of(unshot) * area
};

// A node waiting to be split, with the hits that reached it.
struct Candidate {
  float priority;
  uint64_t key;  // breaks ties in a fixed order
  int node;
  std::vector<uint32_t> hits;
};
struct ByPriority {
  bool operator()(const Candidate* a, const Candidate* b) const {
    if (a->priority != b->priority) return a->priority < b->priority;
    return a->key > b->key;
  }
};

class StochasticSolver {
 public:
  StochasticSolver(const PatchScene& scene, ElementTree& tree, const Oracle& oracle,
                   const SolverSettings& settings)
      : scene_(scene),
        tree_(tree),
        oracle_(oracle),
        settings_(settings),
        sampler_(scene, settings.seed) {}

  SolverStats run();

 private:
  std::vector<Source> collect_sources();
  void shoot(const std::vector<Source>& sources, uint64_t rays, int iteration);
  // Fills the value of every hit in `c` at its node's level and returns the node's priority
  // (kNoValue if the node cannot be split).
  float evaluate(Candidate& c, const std::vector<Source>& sources, SolverStats& local);
  double timed_kernel(const OracleInput& in, SolverStats& local) const;
  void refine(const std::vector<Source>& sources, size_t leaf_target, double* epsilon);
  void deposit(double epsilon);

  const PatchScene& scene_;
  ElementTree& tree_;
  const Oracle& oracle_;
  const SolverSettings& settings_;
  FormFactorSampler sampler_;
  std::vector<Hit> hits_;
  SolverStats stats_;
};

std::vector<Source> StochasticSolver::collect_sources() {
  std::vector<Source> sources;
  for (int e = 0; e < int(tree_.size()); ++e) {
    Element& element = tree_[e];
    if (!element.is_leaf()) continue;
    double power = scalar_of(element.unshot) * element.area;
    if (power > 0) sources.push_back({e, element.unshot, power});
    element.unshot = RGB(0);  // shot in this iteration
  }
  return sources;
}

void StochasticSolver::shoot(const std::vector<Source>& sources, uint64_t rays, int iteration) {
  std::vector<double> cumulative(sources.size());
  double total = 0;
  for (size_t i = 0; i < sources.size(); ++i) cumulative[i] = total += sources[i].power;
  const std::vector<Patch>& patches = scene_.patches();
  float jitter = hash_float(hash_values({settings_.seed, uint64_t(iteration), 0x5eedULL}));
  hits_.assign(rays, Hit{});
  double power_per_ray = total / double(rays);
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, rays, 4096), [&](const auto& range) {
    for (uint64_t r = range.begin(); r != range.end(); ++r) {
      double x = (double(r) + jitter) / double(rays) * total;
      size_t s = std::min(size_t(std::upper_bound(cumulative.begin(), cumulative.end(), x) -
                                 cumulative.begin()),
                          sources.size() - 1);
      const Source& source = sources[s];
      const Element& element = tree_[source.element];
      const Patch& patch = patches[element.patch];
      PCG32 rng(hash_values({settings_.seed, uint64_t(iteration), r}), 0);
      Point3 origin = element.sample({rng.uniform(), rng.uniform()});
      Vec3 local = sample_cosine_hemisphere({rng.uniform(), rng.uniform()});
      Vec3 d = Frame::from_z(patch.normal).from_local(local);
      SurfaceInteraction at;
      at.p = origin;
      at.n = patch.normal;
      std::optional<PatchHit> hit = scene_.intersect(at.spawn_ray(d));
      if (!hit) continue;
      Hit& h = hits_[r];
      h.node = hit->patch;
      auto [a, b] = patches[hit->patch].coordinates(hit->p);
      h.a = a;
      h.b = b;
      h.source = int(s);
      h.power = source.unshot * float(power_per_ray / scalar_of(source.unshot));
    }
  });
  hits_.erase(std::remove_if(hits_.begin(), hits_.end(), [](const Hit& h) { return h.node < 0; }),
              hits_.end());
  stats_.escaped_rays += rays - hits_.size();
}

// The kernel's own time, measured on one pair in 16 (chosen by the pair's keys) as the mean
// of a few calls between two clock reads, since one read costs as much as a cheap kernel. The
// repeats are taken out of the refinement's time again, and an interval far beyond any
// kernel (rs on 100 samples takes a few microseconds) is the thread being preempted, which
// the factor of 16 would otherwise turn into a share of several percent: it is not counted.
double StochasticSolver::timed_kernel(const OracleInput& in, SolverStats& local) const {
  constexpr int kRepeats = 4;
  constexpr double kPreempted = 1e-4;  // seconds per call
  double kernel = 0;
  auto k0 = SolverClock::now();
  for (int r = 0; r < kRepeats; ++r) kernel = oracle_.kernel(in);
  double per_call = seconds_since(k0) / kRepeats;
  local.refine_thread_seconds -= (kRepeats - 1) * per_call;
  if (per_call < kPreempted) local.oracle_seconds += 16 * per_call;
  return kernel;
}

float StochasticSolver::evaluate(Candidate& c, const std::vector<Source>& sources,
                                 SolverStats& local) {
  auto t0 = SolverClock::now();
  const Element& node = tree_[c.node];
  int level = node.level;
  if (!tree_.splittable(c.node, settings_.min_area)) {
    for (uint32_t h : c.hits) hits_[h].value[level] = kNoValue;
    return kNoValue;
  }
  // One kernel per distinct source among the hits.
  std::sort(c.hits.begin(), c.hits.end(), [&](uint32_t x, uint32_t y) {
    return hits_[x].source != hits_[y].source ? hits_[x].source < hits_[y].source : x < y;
  });
  double rho = scalar_of(scene_.patches()[node.patch].reflectance);
  FormFactorSamples samples;
  float priority = kNoValue;
  for (size_t i = 0; i < c.hits.size();) {
    int s = hits_[c.hits[i]].source;
    const Element& source = tree_[sources[s].element];
    sampler_.sample(node, source, oracle_.lines(), oracle_.points(), &samples);
    OracleInput in{node.area, source.area, scene_.total_area(), samples.F, samples.point_factors};
    double kernel = (mix_bits(node.key() ^ (source.key() << 1)) & 15) == 0
                        ? timed_kernel(in, local)
                        : oracle_.kernel(in);
    float value = float(rho * kernel * scalar_of(sources[s].unshot));
    ++local.oracle_calls;
    for (; i < c.hits.size() && hits_[c.hits[i]].source == s; ++i) {
      Hit& h = hits_[c.hits[i]];
      h.value[level] = level == 0 ? value : std::min(h.value[level - 1], value);
      priority = std::max(priority, h.value[level]);
    }
  }
  local.form_factor_rays += samples.rays;
  local.singular_pairs += samples.singular;
  local.refine_thread_seconds += seconds_since(t0);
  return priority;
}

void StochasticSolver::refine(const std::vector<Source>& sources, size_t leaf_target,
                              double* epsilon) {
  auto start = SolverClock::now();
  double parallel_seconds = 0;  // wall time of the parallel kernel evaluations
  bool fixed = settings_.epsilon.has_value();
  std::vector<std::unique_ptr<Candidate>> store;
  std::priority_queue<Candidate*, std::vector<Candidate*>, ByPriority> queue;

  // Evaluates new candidates in parallel, then queues them in order.
  auto admit = [&](std::vector<std::unique_ptr<Candidate>>& fresh) {
    std::vector<SolverStats> local(fresh.size());
    auto t0 = SolverClock::now();
    tbb::parallel_for(size_t(0), fresh.size(), [&](size_t i) {
      fresh[i]->priority = evaluate(*fresh[i], sources, local[i]);
    });
    parallel_seconds += seconds_since(t0);
    for (size_t i = 0; i < fresh.size(); ++i) {
      stats_.oracle_calls += local[i].oracle_calls;
      stats_.form_factor_rays += local[i].form_factor_rays;
      stats_.singular_pairs += local[i].singular_pairs;
      stats_.oracle_seconds += local[i].oracle_seconds;
      stats_.refine_thread_seconds += local[i].refine_thread_seconds;
      if (fresh[i]->priority != kNoValue && (!fixed || fresh[i]->priority >= *epsilon))
        queue.push(fresh[i].get());
      store.push_back(std::move(fresh[i]));
    }
    fresh.clear();
  };

  // The patch roots that rays reached.
  std::vector<std::unique_ptr<Candidate>> fresh;
  {
    std::vector<std::vector<uint32_t>> by_patch(tree_.patch_count());
    for (uint32_t h = 0; h < hits_.size(); ++h) by_patch[hits_[h].node].push_back(h);
    for (int p = 0; p < tree_.patch_count(); ++p)
      if (!by_patch[p].empty())
        fresh.push_back(std::make_unique<Candidate>(
            Candidate{0, tree_[p].key(), p, std::move(by_patch[p])}));
  }
  admit(fresh);

  float last = fixed ? float(*epsilon) : kInfinity;
  constexpr size_t kBatch = 256;
  while (!queue.empty()) {
    if (!fixed && tree_.leaf_count() >= leaf_target) break;
    // A batch of the best nodes; with a leaf budget no more splits than it has room for.
    std::vector<Candidate*> batch;
    size_t splits = 0;
    size_t room = fixed ? kBatch : (leaf_target - tree_.leaf_count() + 2) / 3;
    while (!queue.empty() && batch.size() < kBatch && splits < room) {
      Candidate* c = queue.top();
      queue.pop();
      if (tree_[c->node].is_leaf()) ++splits;
      batch.push_back(c);
    }
    for (Candidate* c : batch) {
      last = std::min(last, c->priority);
      if (tree_[c->node].is_leaf()) tree_.subdivide(c->node);
      // Route the hits that go on to the children (all of them with a leaf budget: the
      // final epsilon is known only at the end).
      std::array<std::vector<uint32_t>, 4> children;
      int level = tree_[c->node].level;
      int first = tree_[c->node].first_child;
      for (uint32_t h : c->hits) {
        Hit& hit = hits_[h];
        if (fixed && hit.value[level] < *epsilon) continue;
        hit.node = tree_.child_at(c->node, &hit.a, &hit.b);
        children[hit.node - first].push_back(h);
      }
      c->hits.clear();
      c->hits.shrink_to_fit();
      for (int k = 0; k < 4; ++k)
        if (!children[k].empty())
          fresh.push_back(std::make_unique<Candidate>(
              Candidate{0, tree_[first + k].key(), first + k, std::move(children[k])}));
    }
    admit(fresh);
  }
  if (!fixed) *epsilon = last;
  // The serial rest (queueing, splitting, routing hits) counts once.
  stats_.refine_thread_seconds += seconds_since(start) - parallel_seconds;
}

void StochasticSolver::deposit(double epsilon) {
  for (const Hit& h : hits_) {
    int node = h.node;
    int level = tree_[node].level;
    // The first level whose value is below epsilon accepted the pair.
    int accept = level;
    for (int l = 0; l < level; ++l)
      if (h.value[l] < epsilon) {
        accept = l;
        break;
      }
    for (int l = level; l > accept; --l) node = tree_[node].parent;
    tree_[node].received += h.power;
  }
}

SolverStats StochasticSolver::run() {
  const std::vector<Patch>& patches = scene_.patches();
  double emitted = 0, area = 0, rho_area = 0;
  for (const Patch& p : patches) {
    emitted += scalar_of(p.emission) * p.area;
    area += p.area;
    rho_area += scalar_of(p.reflectance) * p.area;
  }
  // The share of the remaining rays each iteration takes: what is left of the power after
  // one bounce is about rho times what was shot, so iteration k carries about (1 - rho)
  // of all the power still to be shot.
  double ratio = area > 0 ? std::clamp(rho_area / area, 0.0, 0.95) : 0;
  uint64_t remaining = settings_.rays;
  // Iterating until a thousandth of the rays is left leaves about that share of the power
  // unshot (the solution's truncation bias, reported as unshot_fraction).
  uint64_t min_batch = std::max<uint64_t>(1000, settings_.rays / 1000);
  double shot_total = 0, epsilon = settings_.epsilon.value_or(0);
  ProgressReporter progress(int64_t(settings_.rays), "radiosity", settings_.quiet);
  for (int iteration = 0; iteration < settings_.max_iterations && remaining > 0; ++iteration) {
    std::vector<Source> sources = collect_sources();
    if (sources.empty()) break;
    double power = 0;
    for (const Source& s : sources) power += s.power;
    uint64_t rays = iteration + 1 == settings_.max_iterations
                        ? remaining
                        : std::max(min_batch, uint64_t(std::llround(remaining * (1 - ratio))));
    rays = std::min(rays, remaining);
    if (remaining - rays < min_batch) rays = remaining;

    auto t0 = SolverClock::now();
    shoot(sources, rays, iteration);
    stats_.shoot_seconds += seconds_since(t0);

    t0 = SolverClock::now();
    size_t target = 0;
    if (!settings_.epsilon) {
      // This iteration's share of the leaf budget, as its share of all the power shot.
      shot_total += power;
      double expected_total = shot_total + power * ratio / (1 - ratio);
      double share = remaining == rays ? 1 : std::min(1.0, shot_total / expected_total);
      target = size_t(std::llround(settings_.target_elements * share));
    }
    refine(sources, target, &epsilon);
    deposit(epsilon);
    stats_.refine_seconds += seconds_since(t0);

    t0 = SolverClock::now();
    tree_.push_pull();
    stats_.push_pull_seconds += seconds_since(t0);

    double unshot = 0;
    for (int e = 0; e < int(tree_.size()); ++e)
      if (tree_[e].is_leaf()) unshot += scalar_of(tree_[e].unshot) * tree_[e].area;
    if (power > 0) ratio = std::clamp(unshot / power, 0.0, 0.95);
    stats_.unshot_fraction = emitted > 0 ? unshot / emitted : 0;
    stats_.power_rays += rays;
    remaining -= rays;
    ++stats_.iterations;
    progress.update(int64_t(rays));
  }
  progress.done();
  for (int e = 0; e < int(tree_.size()); ++e)
    if (tree_[e].is_leaf() && !tree_.splittable(e, settings_.min_area)) ++stats_.at_min_area;
  hits_.clear();
  hits_.shrink_to_fit();
  stats_.epsilon = epsilon;
  return stats_;
}

}  // namespace

SolverStats solve_stochastic(const PatchScene& scene, ElementTree& tree, const Oracle& oracle,
                             const SolverSettings& settings) {
  return StochasticSolver(scene, tree, oracle, settings).run();
}

}  // namespace entropic

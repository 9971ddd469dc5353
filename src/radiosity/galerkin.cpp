// Galerkin hierarchical radiosity (Hanrahan, Salzman and Aupperle 1991) with explicit links and
// a cluster hierarchy above the patches (clusters.h), deterministic: piecewise-constant
// radiosity on the leaves, B = E + rho sum_links F_pq B_q solved by Jacobi iteration.
//
// Refine(p, q), for the candidate link receiver p <- source q: the oracle reads lines() point
// pairs (FormFactorSampler, x_k on p, y_k on q) and gives the kernel tau_pq; the pair is
// refined while
//     rho_p tau_pq B_q >= epsilon                                  (eq. 5.11)
// with rho_p and B_q as scalars (scalar_of). Refining splits the larger node (by area) of the
// two that can be split (clusters always can; elements while their children would not be
// below minarea) and recurses on the pairs of its children with the other node; a cluster's
// link to itself becomes the links among all its children (but no patch's to itself: a
// planar patch does not see itself). A pair whose value is 0 (it transports nothing by the
// oracle's measure) is never refined, even with epsilon = 0. If all of a pair's lines are
// blocked but some face each other, the oracle reads the unoccluded kernels times Laplace's
// (0 + 1) / (N + 2) (FormFactorSamples::assume_partly_visible): a pair refused as hidden is
// never looked at again, and the office lost light seen through gaps (a strip of sky under a
// window sill) to pairs refused after a few blocked lines.
//
// A pair that is not refined becomes the link p <- q, keeping tau_pq (to re-evaluate the rule
// with a new B) and F_pq, estimated on lines of its own (as many as the oracle's, at least
// kLinkLines) from point-to-element factors (FormFactorSampler::transfer): the mean of
// F_{x_k -> e_k} V(x_k, y_k) over stratified receiver points x_k, with y_k on element e_k of
// the source. Not A_q mean(F_k) from the oracle's lines (eq. 5.10): the oracle accepts the
// pairs whose lines happened to estimate low, so that F would be biased low (a closed box
// lost a third of its power with one line), and its variance is infinite for elements that
// share an edge (F_k ~ 1/r^2 there): in a closed box Jacobi diverged at 1 and 4 lines, and at
// 64 some leaves came out 17 times too bright. Links with F_pq = 0 and tau_pq = 0 are not
// kept.
//
// Clusters (clusters.h): a cluster node's points are uniform over the areas of its patches.
// The links' F_pq see each point on the patch it falls on, with that patch's orientation, so
// they estimate the form factor between the unions of patches without bias: the form factors
// of a closed scene's clusters still sum to 1, and no light reaches the back of a patch. What
// is approximate is that a cluster has one radiosity (the area-weighted mean of its patches')
// and spreads what it receives over its patches as one irradiance (the isotropic
// approximation), so a link with a cluster side must be refined while the power it carries
// matters, also where the cluster's patches mostly face away. The oracle therefore takes the
// cosine at a cluster point as |cos| (SurfacePoint::in_cluster), as if its patch faced the
// other point: a bound on the oriented kernel, exact for patches that face each other. The
// oriented kernel is 0 for three quarters of the office's root pairs, and the isotropic mean
// projected-area factor 1/4 underestimates a cluster of patches facing the other node (a
// wall) up to 4 times per side. The OracleInput of a cluster has its area (its patches' sum)
// and rho_p is the area-weighted mean reflectance; a pair with a cluster side takes at least
// kClusterLines lines.
//
// Iteration (Jacobi, radiosity norm): gather (links.h) then push-pull (Hierarchy::push_pull)
// until the total power changes by less than `tolerance` (relatively) or max_iterations; then
// BF refinement re-evaluates every link with the new B and refines those that now fail the
// rule (refinement only goes deeper), and the iterations go on from the current B: up to
// kMaxRounds rounds, ending early when a round refines nothing.
//
// targetelements: refinement is best-first, a priority queue of candidate pairs by
// rho tau B, split in decreasing value while the leaf budget has room (as stochastic.cpp
// does). An element the budget cannot split counts as at minarea (the other node of its pair
// is split if it can be), and the round ends at the first pair that then cannot be refined at
// all: its value is the epsilon found. Two rounds: the first refines with B = E and gets the
// share (1 - mean rho) of the new leaves, the share of the final power that E accounts for;
// the second refines with the converged B to the full count. A target below the number of
// patches subdivides nothing, and links stop at the first pair of patches.
//
// Determinism: the lines of a pair are seeded by the nodes' keys (element place, cluster
// index); candidates are evaluated in parallel, in batches, as pure functions of the pair;
// subdivisions are made serially in queue order (value, then node indices); gathering sums
// each receiver's links in a fixed order. One and two threads give the same bits.
#include <tbb/combinable.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <queue>

#include "core/progress.h"
#include "radiosity/clusters.h"
#include "radiosity/form_factor.h"
#include "radiosity/hierarchy.h"
#include "radiosity/links.h"
#include "radiosity/solver.h"

namespace entropic {

namespace {

constexpr int kMaxRounds = 4;
constexpr int kClusterLines = 16;  // at least, for a pair with a cluster side
constexpr int kLinkLines = 4;      // at least, for a link's F_pq (strata of the receiver)
constexpr size_t kBatch = 256;  // candidates split between two parallel evaluations
constexpr float kUnknown = -1;  // a candidate's F_pq before it becomes a link

struct Candidate {
  float value;  // rho_p tau_pq B_q
  Link link;
};

struct ByValue {
  bool operator()(const Candidate& a, const Candidate& b) const {
    if (a.value != b.value) return a.value < b.value;
    if (a.link.receiver != b.link.receiver) return b.link.receiver < a.link.receiver;
    return b.link.source < a.link.source;
  }
};

class GalerkinSolver {
 public:
  GalerkinSolver(const PatchScene& scene, ElementTree& tree, const Oracle& oracle,
                 const SolverSettings& settings)
      : scene_(scene),
        tree_(tree),
        oracle_(oracle),
        settings_(settings),
        sampler_(scene, settings.seed),
        clusters_(tree),
        hierarchy_(tree, clusters_, settings.min_area) {}

  SolverStats run();

 private:
  float value(const Link& l) const {
    return float(hierarchy_.rho(l.receiver) * l.tau * scalar_of(hierarchy_.radiosity(l.source)));
  }
  bool can_split(const Link& l) const {
    return l.receiver == l.source || hierarchy_.splittable(l.receiver) ||
           hierarchy_.splittable(l.source);
  }
  // The node refining the pair splits: the larger of those that can be split, counting leaf
  // elements only if `new_leaves` (the leaf budget has room); none if neither can.
  std::optional<NodeRef> split_side(const Link& l, bool new_leaves) const;
  // Appends the candidate pairs that replace pair `l` refined at `side` (subdividing a leaf
  // if needed).
  void split(const Link& l, NodeRef side, std::vector<Candidate>* fresh);
  // The lines of a pair: the oracle's, and at least kClusterLines with a cluster side.
  int lines(const Link& l) const {
    bool cluster = l.receiver.is_cluster() || l.source.is_cluster();
    return cluster ? std::max(oracle_.lines(), kClusterLines) : oracle_.lines();
  }
  // Runs body(i, samples) for i < count in parallel, counting the rays it traces.
  template <typename Body>
  void trace(size_t count, const Body& body);
  // The oracle's tau and the value of new candidates, in parallel.
  void evaluate(std::vector<Candidate>& fresh);
  // F_pq of the new links, from lines of their own, in parallel; drops the links with
  // F_pq = 0 and tau_pq = 0.
  void estimate_form_factors(std::vector<Link>& links);
  // One round of refinement of links_ (and of `fresh`, not yet evaluated); with a leaf target
  // (0 with an epsilon) sets *epsilon to the threshold it reached. Returns whether it split
  // anything.
  bool refine(std::vector<Candidate> fresh, size_t leaf_target, double* epsilon);
  void iterate();

  const PatchScene& scene_;
  ElementTree& tree_;
  const Oracle& oracle_;
  const SolverSettings& settings_;
  FormFactorSampler sampler_;
  ClusterTree clusters_;
  Hierarchy hierarchy_;
  std::vector<Link> links_;  // sorted (sort_links)
  std::vector<float> gains_;  // contraction_gains of links_
  SolverStats stats_;
};

std::optional<NodeRef> GalerkinSolver::split_side(const Link& l, bool new_leaves) const {
  if (l.receiver == l.source) return l.receiver;  // a cluster's link to itself
  auto can = [&](NodeRef n) {
    return hierarchy_.splittable(n) && (new_leaves || !hierarchy_.adds_leaves(n));
  };
  bool receiver = can(l.receiver), source = can(l.source);
  if (receiver && source)
    return hierarchy_.area(l.receiver) >= hierarchy_.area(l.source) ? l.receiver : l.source;
  if (receiver) return l.receiver;
  if (source) return l.source;
  return std::nullopt;
}

void GalerkinSolver::split(const Link& l, NodeRef side, std::vector<Candidate>* fresh) {
  std::vector<NodeRef> children;
  if (l.receiver == l.source) {
    hierarchy_.children(l.receiver, &children);
    for (NodeRef a : children)
      for (NodeRef b : children)
        if (a != b || a.is_cluster()) fresh->push_back({0, {a, b, kUnknown, 0}});
    return;
  }
  hierarchy_.children(side, &children);
  for (NodeRef c : children)
    fresh->push_back({0, side == l.receiver ? Link{c, l.source, kUnknown, 0}
                                            : Link{l.receiver, c, kUnknown, 0}});
}

template <typename Body>
void GalerkinSolver::trace(size_t count, const Body& body) {
  tbb::combinable<uint64_t> rays, singular;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 16), [&](const auto& range) {
    FormFactorSamples samples;
    for (size_t i = range.begin(); i != range.end(); ++i) body(i, samples);
    rays.local() += samples.rays;
    singular.local() += samples.singular;
  });
  // Integer sums: the same whatever the threads.
  stats_.form_factor_rays += rays.combine(std::plus<>());
  stats_.singular_pairs += singular.combine(std::plus<>());
}

void GalerkinSolver::evaluate(std::vector<Candidate>& fresh) {
  trace(fresh.size(), [&](size_t i, FormFactorSamples& samples) {
    Link& l = fresh[i].link;
    sampler_.sample(NodePoints(hierarchy_, l.receiver), NodePoints(hierarchy_, l.source),
                    lines(l), oracle_.points(), &samples);
    samples.assume_partly_visible();
    OracleInput in{hierarchy_.area(l.receiver), hierarchy_.area(l.source), scene_.total_area(),
                   samples.F, samples.point_factors};
    l.tau = float(oracle_.kernel(in));
    fresh[i].value = value(l);
  });
  stats_.oracle_calls += fresh.size();
}

void GalerkinSolver::estimate_form_factors(std::vector<Link>& links) {
  ProgressReporter progress(int64_t(links.size()), "radiosity: link form factors",
                            settings_.quiet);
  trace(links.size(), [&](size_t i, FormFactorSamples& samples) {
    Link& l = links[i];
    if (l.F == kUnknown)
      l.F = float(sampler_.transfer(NodePoints(hierarchy_, l.receiver),
                                    NodePoints(hierarchy_, l.source),
                                    std::max(lines(l), kLinkLines), &samples));
    if (i % 1024 == 0) progress.update(1024);
  });
  progress.done();
  std::erase_if(links, [](const Link& l) { return l.F == 0 && l.tau == 0; });
}

bool GalerkinSolver::refine(std::vector<Candidate> fresh, size_t leaf_target, double* epsilon) {
  bool fixed = settings_.epsilon.has_value();
  // Progress in leaves towards the budget (with an epsilon their number is not known ahead,
  // and only the links' form factors report).
  size_t start = tree_.leaf_count();
  ProgressReporter progress(int64_t(std::max(leaf_target, start + 1) - start),
                            fmt::format("radiosity: refinement round {}", stats_.rounds + 1),
                            settings_.quiet || fixed);
  float threshold = fixed ? float(*settings_.epsilon) : 0;
  std::priority_queue<Candidate, std::vector<Candidate>, ByValue> queue;
  std::vector<Link> kept;
  std::vector<float> blocked;  // values of pairs that neither node can refine
  auto offer = [&](const Candidate& c) {
    if (c.value > 0 && c.value >= threshold) {
      if (can_split(c.link)) {
        queue.push(c);
        return;
      }
      blocked.push_back(c.value);
    }
    kept.push_back(c.link);
  };
  for (const Link& l : links_) offer({value(l), l});
  links_.clear();
  links_.shrink_to_fit();
  evaluate(fresh);
  for (const Candidate& c : fresh) offer(c);

  bool any = false;
  // The threshold reached with a leaf budget: the value of the best pair left when the budget
  // ran out, or (if it did not) the least value split. Values are not monotone down the
  // hierarchy (a pair's own lines may find more than its parent's did), so the least value
  // split can lie far below the first pair refused.
  float reached = -1, least = std::numeric_limits<float>::infinity();
  std::vector<std::pair<Candidate, NodeRef>> batch;  // with the side to split
  while (!queue.empty()) {
    size_t leaves = tree_.leaf_count();
    size_t room = fixed ? std::numeric_limits<size_t>::max()
                        : (leaf_target > leaves ? (leaf_target - leaves + 2) / 3 : 0);
    // The best candidates, as many splits of leaves as the budget has room for; a leaf it
    // cannot pay for counts as at minarea. The first pair that then cannot be refined at all
    // ends the round: its value is the threshold reached.
    batch.clear();
    size_t splits = 0;
    while (!queue.empty() && batch.size() < kBatch) {
      std::optional<NodeRef> side = split_side(queue.top().link, splits < room);
      if (!side) break;
      splits += hierarchy_.adds_leaves(*side);
      batch.emplace_back(queue.top(), *side);
      queue.pop();
    }
    if (batch.empty()) {
      reached = queue.top().value;
      break;
    }
    fresh.clear();
    for (const auto& [c, side] : batch) {
      least = std::min(least, c.value);
      split(c.link, side, &fresh);
    }
    progress.update(int64_t(tree_.leaf_count() - leaves));
    any = true;
    evaluate(fresh);
    for (const Candidate& c : fresh) offer(c);
  }
  for (; !queue.empty(); queue.pop()) kept.push_back(queue.top().link);
  progress.done();
  estimate_form_factors(kept);
  if (!fixed && any) *epsilon = reached >= 0 ? reached : least;
  double used = fixed ? threshold : *epsilon;
  stats_.at_min_area = size_t(std::count_if(blocked.begin(), blocked.end(),
                                            [&](float v) { return v >= used; }));
  links_ = std::move(kept);
  sort_links(links_);
  gains_ = contraction_gains(links_, hierarchy_);
  return any;
}

void GalerkinSolver::iterate() {
  double before = hierarchy_.total_power();
  for (int k = 0; k < settings_.max_iterations; ++k) {
    auto t0 = SolverClock::now();
    gather(links_, hierarchy_);
    stats_.gather_seconds += seconds_since(t0);
    t0 = SolverClock::now();
    hierarchy_.push_pull(gains_);
    stats_.push_pull_seconds += seconds_since(t0);
    ++stats_.iterations;
    double after = hierarchy_.total_power();
    if (std::abs(after - before) <= settings_.tolerance * std::abs(after)) break;
    before = after;
  }
}

SolverStats GalerkinSolver::run() {
  if (tree_.patch_count() == 0) return stats_;
  bool fixed = settings_.epsilon.has_value();
  int rounds = fixed ? kMaxRounds : 2;
  double epsilon = settings_.epsilon.value_or(0);
  // B = E on every node to begin with.
  hierarchy_.push_pull();
  size_t patches = size_t(tree_.patch_count());
  size_t target = settings_.target_elements;
  size_t first_target =
      target > patches
          ? patches + size_t(std::llround(double(target - patches) * (1 - clusters_[0].rho)))
          : target;
  for (int round = 0; round < rounds; ++round) {
    auto t0 = SolverClock::now();
    std::vector<Candidate> fresh;  // the first round starts from the root's link to itself
    if (round == 0) fresh.push_back({0, {hierarchy_.root(), hierarchy_.root(), kUnknown, 0}});
    bool split = refine(std::move(fresh), round == 0 ? first_target : target, &epsilon);
    stats_.refine_seconds += seconds_since(t0);
    ++stats_.rounds;
    // With unchanged links the B of the last round is already the solution.
    if (round > 0 && !split) break;
    iterate();
  }
  stats_.links = links_.size();
  stats_.epsilon = epsilon;
  return stats_;
}

}  // namespace

SolverStats solve_galerkin(const PatchScene& scene, ElementTree& tree, const Oracle& oracle,
                           const SolverSettings& settings) {
  return GalerkinSolver(scene, tree, oracle, settings).run();
}

}  // namespace entropic

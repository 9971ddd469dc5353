// The radiosity solvers: they refine the element hierarchy with an oracle and compute every
// element's radiosity.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "radiosity/element.h"
#include "radiosity/oracle.h"
#include "radiosity/patches.h"

namespace entropic {

struct SolverSettings {
  uint64_t rays = 1000000;         // stochastic: power-distribution rays in all
  std::optional<double> epsilon;   // the oracle threshold, or
  size_t target_elements = 0;      // the number of leaf elements to end with (then no epsilon)
  double min_area = 0;             // elements are not split below this area
  int max_iterations = 50;         // stochastic: in all; galerkin: per refinement round
  double tolerance = 1e-3;         // galerkin: relative change of the power that ends iterating
  uint64_t seed = 0;
  bool quiet = false;
};

struct SolverStats {
  int iterations = 0;             // galerkin: Jacobi iterations over all rounds
  int rounds = 0;                 // galerkin: refinement rounds
  uint64_t power_rays = 0;        // stochastic: rays that distributed power
  uint64_t escaped_rays = 0;      // stochastic: power rays that left an open scene
  uint64_t form_factor_rays = 0;  // the oracles' lines (visibility rays)
  uint64_t oracle_calls = 0;      // candidate links evaluated
  uint64_t links = 0;             // galerkin: links at the end
  uint64_t singular_pairs = 0;    // point pairs closer than the form-factor distance bound
  // stochastic: leaves too small to split (minarea or the deepest level); galerkin: links
  // that would have been split but reached minarea
  uint64_t at_min_area = 0;
  double epsilon = 0;             // the threshold used (found, with target_elements)
  double shoot_seconds = 0, refine_seconds = 0, push_pull_seconds = 0;
  double gather_seconds = 0;      // galerkin: gathering along the links
  // Thread-seconds of the refinement and, within it, of the oracles' kernels alone (beyond
  // their form-factor rays): the oracle's own cost (stochastic).
  double refine_thread_seconds = 0, oracle_seconds = 0;
  double unshot_fraction = 0;     // stochastic: power left unshot at the end / power emitted
};

// Hierarchical Monte Carlo radiosity (stochastic Jacobi with per-ray refinement).
SolverStats solve_stochastic(const PatchScene& scene, ElementTree& tree, const Oracle& oracle,
                             const SolverSettings& settings);

// Galerkin hierarchical radiosity (deterministic, with links and clusters).
SolverStats solve_galerkin(const PatchScene& scene, ElementTree& tree, const Oracle& oracle,
                           const SolverSettings& settings);

// Scalars of RGB quantities for the oracles (digest A24): luminance.
inline double scalar_of(const RGB& c) { return c.luminance(); }

// The solvers' phase times.
using SolverClock = std::chrono::steady_clock;
inline double seconds_since(SolverClock::time_point t0) {
  return std::chrono::duration<double>(SolverClock::now() - t0).count();
}

}  // namespace entropic

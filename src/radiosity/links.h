// The links of Galerkin hierarchical radiosity (Hanrahan, Salzman and Aupperle's
// interactions): receiver p gathers the radiosity of source q through the form factor F_pq.
// Links dominate the memory, so one takes 16 bytes: two node indices and two floats.
#pragma once

#include <vector>

#include "radiosity/hierarchy.h"

namespace entropic {

struct Link {
  NodeRef receiver, source;
  float F;    // F_pq = A_q mean(F_k) (eq. 5.10)
  // The oracle's kernel tau_pq: BF refinement re-evaluates rho_p tau_pq B_q (eq. 5.11) with
  // each new B without tracing its lines again.
  float tau;
};
static_assert(sizeof(Link) == 16);

// Orders links by receiver, then source: the order in which gathering sums.
void sort_links(std::vector<Link>& links);

// The first half of a Jacobi step: every receiver p gathers the power A_p sum F_pq B_q over
// its links into its received power. In parallel over receivers, each summing in link
// order, so the result does not depend on the threads. `links` must be sorted.
void gather(const std::vector<Link>& links, Hierarchy& hierarchy);

// Per element, for Hierarchy::push_pull: the factor that keeps Jacobi contracting. A leaf's
// row of the operator sums rho (largest channel) times the form factors it gathers through,
// its own links and its ancestors'. Jacobi converges if every row is below 1; a row may
// exceed 1/rho where overlapping coplanar polygons both pass the visibility test (the
// office's lamp panels on their fixtures), and the iteration then diverges. Where a row
// exceeds kMaxRow, the leaf's gain scales it to kMaxRow; elsewhere the gain is 1. (Rows of
// the hierarchy's leaves legitimately exceed 1 where a leaf gathers through its ancestors'
// mean form factors, so capping the form factor sums at 1 would lose power.)
inline constexpr double kMaxRow = 0.95;
std::vector<float> contraction_gains(const std::vector<Link>& links, const Hierarchy& hierarchy);

}  // namespace entropic

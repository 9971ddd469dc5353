// "is": smoothness of information (thesis Def. 72): refine while
//     rho_i A_i max{|h_alpha(F_ij) - h_alpha(F^min_ij)|, |h_alpha(F^max_ij) - h_alpha(F_ij)|} B_j
//       >= epsilon,
// KS's test (eq. 2.68) on the information h_alpha (radiosity/hct_entropy.h) instead of the
// kernel. F_ij = A_j mean(F_k) (eq. 5.10); F^min_ij and F^max_ij are read at patch scale,
// A_j min F_k and A_j max F_k, the single-pair estimates [A14], so that all three are form
// factors (raw kernels would depend on the scene's units).
// h_alpha is not monotone, so h_alpha(F^min_ij) need not be the smallest value (footnote 12):
// it is evaluated at the three points as written, with no clamping; an A_j max F_k above 1
// makes h_alpha negative and the difference larger, which refines, as KS would.
#include <algorithm>
#include <cmath>

#include "radiosity/hct_entropy.h"
#include "radiosity/oracle.h"

namespace entropic {
namespace {

class InformationSmoothness final : public Oracle {
 public:
  InformationSmoothness(int lines, double alpha) : Oracle(lines), h_(alpha) {}
  double kernel(const OracleInput& in) const override {
    ValueStats F = sample_stats(in.F);
    if (F.count == 0) return 0;
    double h = h_(in.source_area * F.mean());
    double h_min = h_(in.source_area * F.min);
    double h_max = h_(in.source_area * F.max);
    return in.receiver_area * std::max(std::abs(h - h_min), std::abs(h_max - h));
  }

 private:
  HctTerm h_;
};

constexpr int kDefaultLines = 10;

const Registrar kRegistrar(
    oracle_registry(),
    PluginInfo{"", "is",
               "Smoothness of information rho_i A_i max{|h(F_ij) - h(F^min_ij)|, "
               "|h(F^max_ij) - h(F_ij)|} B_j (Def. 72)",
               {lines_param(kDefaultLines), alpha_param()}},
    [](const ParamDict& params, const OracleContext&) -> std::shared_ptr<const Oracle> {
      return std::make_shared<InformationSmoothness>(read_lines(params, kDefaultLines),
                                                     read_alpha(params));
    });

}  // namespace
}  // namespace entropic

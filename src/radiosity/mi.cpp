// "mi": mutual-information discretisation error (thesis eqs. 2.70-2.71, Def. 76): refine
// while rho_i delta B_j >= epsilon, with the kernel
//     A_i A_j A_T^(alpha-2) delta_alpha / (1 - alpha),   delta_alpha = Fbar^alpha - mean(F_k^alpha)
// (Fbar the mean of the F_k), the gap between the continuous and the discrete generalised
// mutual information of the pair (eqs. 5.25-5.26 as the digest reconstructs them [A15]): what
// refining the link could still add to the scene's information. The kernel is dimensionless.
//  - alpha = 1 (default) is Feixas' classic oracle (eq. 2.71):
//    (A_i A_j / A_T) [mean(F_k ln F_k) - Fbar ln Fbar], in nats (the general form's limit).
//  - The sign [A15]: delta_alpha <= 0 for alpha > 1, so Def. 76's literal test, which
//    multiplies by (1 - alpha), would never refine; dividing by (1 - alpha) gives the
//    magnitude the digest prescribes.
//  - The constant: Def. 76 moves A_T^(2-alpha) into epsilon; it stays here as A_T^(alpha-2)
//    (scene constants stay in the kernels, radiosity/oracle.h), which keeps the kernel
//    continuous in alpha, equal to the classic one at alpha = 1, and epsilon independent of
//    the scene's units (though still not comparable across alpha).
// Computed as a Jensen gap: with p^alpha = p - (alpha - 1) h_alpha(p) (radiosity/hct_entropy.h),
//     delta_alpha / (1 - alpha) = h_alpha(Fbar) - mean h_alpha(F_k) >= 0,
// as h_alpha is concave for alpha > 0; no cancellation near alpha = 1, and 0 for equal or
// all-zero samples.
#include <algorithm>
#include <cmath>

#include "radiosity/hct_entropy.h"
#include "radiosity/oracle.h"

namespace entropic {
namespace {

class MutualInformation final : public Oracle {
 public:
  MutualInformation(int lines, double alpha)
      : Oracle(lines), h_(alpha), area_exponent_(is_shannon_limit(alpha) ? -1 : alpha - 2) {}
  double kernel(const OracleInput& in) const override {
    if (in.F.empty()) return 0;
    double mean_h = 0;
    for (float f : in.F) mean_h += h_(f);
    mean_h /= double(in.F.size());
    // Rounding can leave a hair below 0 for equal samples.
    double gap = std::max(0.0, h_(sample_stats(in.F).mean()) - mean_h);
    return in.receiver_area * in.source_area * std::pow(in.total_area, area_exponent_) * gap;
  }

 private:
  HctTerm h_;
  double area_exponent_;  // alpha - 2, exactly -1 in the Shannon limit
};

constexpr int kDefaultLines = 10;

const Registrar kRegistrar(
    oracle_registry(),
    PluginInfo{"", "mi",
               "Mutual-information discretisation error rho_i A_i A_j A_T^(alpha-2) "
               "delta_alpha/(1-alpha) B_j (eq. 2.71, Def. 76)",
               {lines_param(kDefaultLines), alpha_param()}},
    [](const ParamDict& params, const OracleContext&) -> std::shared_ptr<const Oracle> {
      return std::make_shared<MutualInformation>(read_lines(params, kDefaultLines),
                                                 read_alpha(params));
    });

}  // namespace
}  // namespace entropic

// "ti": transported information (thesis Def. 71): refine while
//     rho_i A_i h_alpha(F_ij) B_j >= epsilon,
// with h_alpha the HCT term (radiosity/hct_entropy.h) and F_ij = A_j mean(F_k) (eq. 5.10).
// h_alpha vanishes at F_ij = 0 and 1 and peaks in between (at 1/e for alpha = 1), so TI spends
// its refinement on the links that carry the most information, not the most power (TP).
// A one-line estimate A_j F_1 can exceed 1, where h_alpha < 0 (digest §9): F_ij is clamped
// to 1, a bound every form factor obeys. h_alpha(1) = 0, so the link is accepted as the
// literal negative kernel would accept it, and the kernel stays >= 0.
#include <algorithm>

#include "radiosity/hct_entropy.h"
#include "radiosity/oracle.h"

namespace entropic {
namespace {

class TransportedInformation final : public Oracle {
 public:
  TransportedInformation(int lines, double alpha) : Oracle(lines), h_(alpha) {}
  double kernel(const OracleInput& in) const override {
    double F_ij = std::min(1.0, in.source_area * sample_stats(in.F).mean());
    return in.receiver_area * h_(F_ij);
  }

 private:
  HctTerm h_;
};

constexpr int kDefaultLines = 1;

const Registrar kRegistrar(
    oracle_registry(),
    PluginInfo{"", "ti", "Transported information rho_i A_i h_alpha(F_ij) B_j (Def. 71)",
               {lines_param(kDefaultLines), alpha_param()}},
    [](const ParamDict& params, const OracleContext&) -> std::shared_ptr<const Oracle> {
      return std::make_shared<TransportedInformation>(read_lines(params, kDefaultLines),
                                                      read_alpha(params));
    });

}  // namespace
}  // namespace entropic

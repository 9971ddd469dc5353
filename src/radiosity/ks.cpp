// "ks": kernel smoothness (thesis eq. 2.68): refine while
//     rho_i max{F^max - F^avg, F^avg - F^min} A_j B_j >= epsilon,
// F^avg = F_ij / A_j = mean(F_k) and F^min, F^max the extreme point-to-point kernels among
// the samples: a link is accepted where the kernel is nearly constant over the pair, so that
// one value stands for it. Adjacent elements make F^max explode (its known weakness).
#include "radiosity/oracle.h"

namespace entropic {
namespace {

class KernelSmoothness final : public Oracle {
 public:
  using Oracle::Oracle;
  double kernel(const OracleInput& in) const override {
    return largest_deviation(sample_stats(in.F)) * in.source_area;
  }
};

constexpr int kDefaultLines = 10;

const Registrar kRegistrar(
    oracle_registry(),
    PluginInfo{"", "ks",
               "Kernel smoothness rho_i max{F^max - F^avg, F^avg - F^min} A_j B_j (eq. 2.68)",
               {lines_param(kDefaultLines)}},
    [](const ParamDict& params, const OracleContext&) -> std::shared_ptr<const Oracle> {
      return std::make_shared<KernelSmoothness>(read_lines(params, kDefaultLines));
    });

}  // namespace
}  // namespace entropic

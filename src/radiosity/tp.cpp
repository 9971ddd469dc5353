// "tp": transported power (thesis eq. 2.66), the classic oracle of Hanrahan, Salzman and
// Aupperle: refine while rho_i A_i F_ij B_j >= epsilon, the power receiver i re-emits due to
// source j, with F_ij = A_j mean(F_k) (eq. 5.10).
#include "radiosity/oracle.h"

namespace entropic {
namespace {

class TransportedPower final : public Oracle {
 public:
  using Oracle::Oracle;
  double kernel(const OracleInput& in) const override {
    return in.receiver_area * in.source_area * sample_stats(in.F).mean();
  }
};

constexpr int kDefaultLines = 1;

const Registrar kRegistrar(
    oracle_registry(),
    PluginInfo{"", "tp", "Transported power rho_i A_i F_ij B_j (eq. 2.66)",
               {lines_param(kDefaultLines)}},
    [](const ParamDict& params, const OracleContext&) -> std::shared_ptr<const Oracle> {
      return std::make_shared<TransportedPower>(read_lines(params, kDefaultLines));
    });

}  // namespace
}  // namespace entropic

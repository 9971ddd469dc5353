// "rs": received radiosity (thesis eq. 2.69): refine while
//     rho_i max{F_ij - min_x F_{x->j}, max_x F_{x->j} - F_ij} B_j >= epsilon,
// over `points` receiver points x, each with a point-to-patch factor F_{x->j} estimated from
// `lines` lines (thesis: 10 x 10). The bracket bounds how far the radiosity received from j
// varies over i: a link is accepted where every point of i sees j alike. F_ij is the mean of
// the point factors, which is A_j mean(F_k) (eq. 5.10) as every point has as many lines.
#include "radiosity/oracle.h"

namespace entropic {
namespace {

class ReceivedRadiosity final : public Oracle {
 public:
  using Oracle::Oracle;
  double kernel(const OracleInput& in) const override {
    return largest_deviation(sample_stats(in.point_factors));
  }
};

constexpr int kDefaultLines = 10;
constexpr int kDefaultPoints = 10;

const Registrar kRegistrar(
    oracle_registry(),
    PluginInfo{"", "rs",
               "Received radiosity rho_i max{F_ij - min_x F_x->j, max_x F_x->j - F_ij} B_j "
               "(eq. 2.69)",
               {lines_param(kDefaultLines),
                {"points", "integer", std::to_string(kDefaultPoints),
                 "receiver points, each with a point-to-patch factor of `lines` lines"}}},
    [](const ParamDict& params, const OracleContext&) -> std::shared_ptr<const Oracle> {
      int points = params.get_int("points", kDefaultPoints);
      if (points < 1) throw_error(params.find("points")->loc, "'points' must be at least 1");
      return std::make_shared<ReceivedRadiosity>(read_lines(params, kDefaultLines), points);
    });

}  // namespace
}  // namespace entropic

#include "radiosity/divergence_oracle.h"

#include "radiosity/oracle.h"

namespace entropic {

namespace {

class DistributionOracle final : public Oracle {
 public:
  DistributionOracle(int lines, SampleWeight weight) : Oracle(lines), weight_(weight) {}
  double kernel(const OracleInput& in) const override {
    return in.receiver_area * in.source_area * weight_(sample_stats(in.F));
  }

 private:
  SampleWeight weight_;
};

// The thesis' runs use 10 lines per link for every oracle of §6.3 (Table 6.2).
constexpr int kDefaultLines = 10;

}  // namespace

DistributionOracleRegistrar::DistributionOracleRegistrar(const char* name, const char* summary,
                                                         SampleWeight weight) {
  oracle_registry().add(
      PluginInfo{"", name, summary, {lines_param(kDefaultLines)}},
      [weight](const ParamDict& params, const OracleContext&) -> std::shared_ptr<const Oracle> {
        return std::make_shared<DistributionOracle>(read_lines(params, kDefaultLines), weight);
      });
}

}  // namespace entropic

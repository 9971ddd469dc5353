// "cycles": the convergence test of Blender Cycles' adaptive sampling, after its description
// (Cycles compares the pixel's full estimate with one from half of its samples, after Dammertz
// et al., "A hierarchical automatic stopping condition for Monte Carlo global illumination"):
//   value = sum_c |mean_c - half_c| / (1e-4 + sqrt(sum_c mean_c))
// with half_c the mean of every second sample; a pixel has converged when value < epsilon
// (Cycles' noise threshold, 0.01 by default). The difference of the two estimates falls as
// 1/sqrt(n); dividing by sqrt(intensity) makes it relative in the way the eye (roughly)
// is. With `"string preset" "cycles"` the adaptive sampler also dilates the unconverged pixels
// to their neighbours, as Cycles does (samplers/adaptive_sampling.h).
#include <cmath>

#include "criteria/criterion.h"
#include "criteria/criterion_params.h"

namespace entropic {

namespace {

class HalfSampleCriterion final : public Criterion {
 public:
  explicit HalfSampleCriterion(float epsilon) : Criterion(epsilon, kHalfMean, 0.5f) {}

 private:
  float value(const NodeSummary& s, const NodeInfo&) const override {
    const RGB mean = s.mean_color(), half = s.half_mean_color();
    double difference = 0, intensity = 0;
    for (int c = 0; c < 3; ++c) {
      difference += std::abs(double(mean[c]) - half[c]);
      intensity += mean[c];
    }
    return float(difference / (1e-4 + std::sqrt(intensity)));
  }
};

const Registrar kRegistrar(
    criterion_registry(),
    PluginInfo{"",
               "cycles",
               "Blender Cycles' convergence test: |full - half-sample estimate| / "
               "sqrt(intensity), summed over RGB",
               {{"epsilon", "float", "0.01", "the noise threshold (Cycles' default 0.01)"}}},
    [](const ParamDict& params, const CriterionContext&) -> std::shared_ptr<const Criterion> {
      return std::make_shared<HalfSampleCriterion>(read_epsilon(params, 0.01f));
    });

}  // namespace

}  // namespace entropic

// "ct": Purgathofer's confidence test (eqs. 2.10, 2.11): keep sampling until the true mean
// lies within +-t of the estimate with confidence 1 - alpha, i.e. stop when
//   t_{1-alpha, n-1} s / sqrt(n) <= t,
// with s the sample standard deviation (n - 1, eq. B.2) and t_{p, r} the p-quantile of
// Student's t with r degrees of freedom (eq. C.4). The value is t_{1-alpha,n-1} s / sqrt(n),
// and epsilon is the tolerance t (0.025, the thesis' setting, in display-referred radiance
// [A4]), so that "refine iff value >= epsilon" is eq. 2.11 failing; equality refines, as for
// every criterion (the thesis leaves the tie unstated).
//
// Which value is tested is not stated for chapter 4; chapter 6, where the same CT run is
// reused (Table 6.3 = Table 4.2), works in luminance, so channels "luminance" is the
// default. Channels "rgb" tests each channel and refines if any fails.
// The quantile is one-sided by default, the literal reading of t_{1-alpha,n-1} [A4]
// (alpha = 0.1, dof 7: 1.415); "two-sided" uses t_{1-alpha/2,n-1}, Purgathofer's interval.
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "criteria/criterion.h"
#include "criteria/criterion_params.h"

namespace entropic {

namespace {

class ConfidenceTest final : public Criterion {
 public:
  ConfidenceTest(float tolerance, double probability, Channels channels)
      : Criterion(tolerance, channels == Channels::RGB ? kChannelStats : kLuminanceStats,
                  0.5f),
        probability_(probability),
        channels_(channels) {
    // Quantiles are costly (an inverse incomplete beta), so the common counts are tabulated.
    quantiles_.resize(kTabulated);
    for (int dof = 1; dof < kTabulated; ++dof) quantiles_[dof] = compute_quantile(dof);
  }

 private:
  static constexpr int kTabulated = 256;

  double compute_quantile(int dof) const {
    return boost::math::quantile(boost::math::students_t(double(dof)), probability_);
  }
  double quantile(int dof) const {
    return dof < kTabulated ? quantiles_[dof] : compute_quantile(dof);
  }

  float value(const NodeSummary& s, const NodeInfo&) const override {
    double variance = 0;
    if (channels_ == Channels::Luminance) {
      variance = s.luminance().variance();
    } else {
      for (const ValueStats& c : s.channels()) variance = std::max(variance, c.variance());
    }
    int n = s.count();
    return float(quantile(n - 1) * std::sqrt(variance / n));
  }

  double probability_;
  Channels channels_;
  std::vector<double> quantiles_;  // by degrees of freedom; [0] unused
};

const Registrar kRegistrar(
    criterion_registry(),
    PluginInfo{"",
               "ct",
               "Confidence test (eq. 2.11): refine while t_{1-alpha,n-1} s/sqrt(n) >= epsilon",
               {{"epsilon", "float", "0.025", "the tolerance t of eq. 2.11"},
                {"alpha", "float", "0.1", "1 - the confidence level, in (0, 1)"},
                {"quantile", "string", "one-sided",
                 "\"one-sided\" (t_{1-alpha}) or \"two-sided\" (t_{1-alpha/2})"},
                {"channels", "string", "luminance",
                 "\"luminance\" or \"rgb\" (every channel must pass)"}}},
    [](const ParamDict& params, const CriterionContext&) -> std::shared_ptr<const Criterion> {
      float tolerance = read_epsilon(params, 0.025f);
      float alpha = params.get_float("alpha", 0.1f);
      if (!(alpha > 0 && alpha < 1))
        throw_error(params.find("alpha")->loc, "alpha must be in (0, 1), got {}", alpha);
      const Choice<bool> sides[] = {{"one-sided", false}, {"two-sided", true}};
      bool two_sided = read_choice(params, "quantile", "one-sided", sides);
      double probability = two_sided ? 1 - alpha / 2.0 : 1 - double(alpha);
      return std::make_shared<ConfidenceTest>(tolerance, probability,
                                              read_channels(params, "luminance"));
    });

}  // namespace

}  // namespace entropic

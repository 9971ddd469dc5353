#include "criteria/divergence_criterion.h"

#include <cmath>
#include <memory>
#include <string>

#include "criteria/criterion.h"
#include "criteria/criterion_params.h"

namespace entropic {

namespace {

class DivergenceCriterion final : public Criterion {
 public:
  DivergenceCriterion(float epsilon, UniformDivergence divergence, bool square_root,
                      Quantities reads)
      : Criterion(epsilon, reads, 1), divergence_(divergence), square_root_(square_root) {}

 private:
  float value(const NodeSummary& s, const NodeInfo&) const override {
    const ValueStats& y = s.luminance();
    double d = divergence_(y);
    if (square_root_) d = std::sqrt(d);
    return float(y.mean() * d / y.count);
  }

  UniformDivergence divergence_;
  bool square_root_;
};

void add_divergence_criterion(const std::string& name, const std::string& summary,
                              UniformDivergence divergence, bool square_root, Quantities reads) {
  PluginInfo info{
      "",
      name,
      summary,
      {{"epsilon", "float", "0.005", "the threshold of the criterion (untuned starting point)"}}};
  criterion_registry().add(
      std::move(info),
      [=](const ParamDict& params, const CriterionContext&) -> std::shared_ptr<const Criterion> {
        return std::make_shared<DivergenceCriterion>(read_epsilon(params, 0.005f), divergence,
                                                     square_root, reads);
      });
}

}  // namespace

DivergenceRegistrar::DivergenceRegistrar(const char* name, const char* thesis_name,
                                         const char* title, UniformDivergence divergence,
                                         Quantities reads) {
  std::string sqrt_name = std::string(name) + "-sqrt";
  add_divergence_criterion(
      name,
      fmt::format("{} divergence of the luminance from uniform (eq. 6.15): refine while "
                  "(1/n) mean(Y) D >= epsilon",
                  title),
      divergence, false, reads);
  add_divergence_criterion(
      sqrt_name,
      fmt::format("Square root of the {} divergence of the luminance from uniform (Def. 80): "
                  "refine while (1/n) mean(Y) sqrt(D) >= epsilon",
                  title),
      divergence, true, reads);
  criterion_registry().add_alias(thesis_name, name);
  criterion_registry().add_alias(std::string(thesis_name) + "1/2", sqrt_name);
}

}  // namespace entropic

#include "builder/integrator_overrides.h"

#include "builder/build.h"
#include "builder/cli_parameter.h"
#include "integrators/integrator.h"
#include "radiosity/oracle.h"
#include "samplers/sampler.h"

namespace entropic {

namespace {

constexpr const char* kRadiosity = "radiosity";

// The integrator whose parameters the overrides follow. A scene without one renders with
// volpath when it has media (build.cpp), whose parameters are path's, so path stands for both.
std::string canonical_integrator(const std::string& name) {
  if (name.empty()) return kDefaultIntegrator;
  const PluginInfo* info = integrator_registry().info(name);
  return info ? info->name : name;
}

// The first radiosity flag given, for the error when the integrator is another.
const char* radiosity_flag(const SceneOverrides& o) {
  if (o.solver) return "--solver";
  if (o.oracle) return "--oracle";
  if (o.lines) return "--lines";
  if (o.rays) return "--rays";
  if (o.epsilon) return "--epsilon";
  if (o.targetelements) return "--targetelements";
  return nullptr;
}

void switch_integrator(SceneEntity& integrator, const std::string& name) {
  FileLoc cli;
  const PluginInfo* info = integrator_registry().info(name);
  if (!info)
    throw_error(cli, "--integrator: unknown integrator '{}'; available: {}", name,
                integrator_registry().names());
  integrator.params = declared_params(integrator.params, info);
  integrator.name = name;
}

const PluginInfo* oracle_of(const SceneEntity& integrator) {
  if (canonical_integrator(integrator.name) != kRadiosity) return nullptr;
  const Parameter* p = integrator.params.find("oracle");
  std::string name = p && !p->strings.empty() ? p->strings[0] : "tp";
  return oracle_registry().info(name);
}

void switch_oracle(SceneEntity& integrator, const std::string& name) {
  FileLoc cli;
  const PluginInfo* oracle = oracle_registry().info(name);
  if (!oracle)
    throw_error(cli, "--oracle: unknown oracle '{}'; available: {}", name,
                oracle_registry().names());
  const PluginInfo* radiosity = integrator_registry().info(kRadiosity);
  std::vector<Parameter> kept;
  for (const Parameter& p : integrator.params.parameters())
    if (declared_param(radiosity, p.name) || declared_param(oracle, p.name)) kept.push_back(p);
  integrator.params = ParamDict(std::move(kept), integrator.params.loc());
  integrator.params.set_string("oracle", name);
}

}  // namespace

void apply_integrator_overrides(SceneEntity& integrator, const SceneOverrides& o) {
  FileLoc cli;
  if (o.integrator) switch_integrator(integrator, *o.integrator);
  if (const char* flag = radiosity_flag(o);
      flag && canonical_integrator(integrator.name) != kRadiosity)
    throw_error(cli, "{} sets a parameter of the radiosity integrator, which the scene does not "
                "use (add --integrator radiosity)", flag);
  if (o.epsilon && o.targetelements)
    throw_error(cli, "--epsilon and --targetelements exclude each other");
  if (o.lines && *o.lines < 1) throw_error(cli, "--lines must be at least 1");
  if (o.rays && *o.rays < 1) throw_error(cli, "--rays must be at least 1");
  if (o.targetelements && *o.targetelements < 1)
    throw_error(cli, "--targetelements must be at least 1");
  if (o.epsilon && !(*o.epsilon >= 0 && std::isfinite(*o.epsilon)))
    throw_error(cli, "--epsilon must be a finite number >= 0");

  ParamDict& params = integrator.params;
  if (o.solver) params.set_string("solver", *o.solver);
  if (o.oracle) switch_oracle(integrator, *o.oracle);
  if (o.lines) params.set_int("lines", *o.lines);
  if (o.rays) params.set_int("rays", *o.rays);
  if (o.epsilon) {
    params.set_float("epsilon", *o.epsilon);
    params.remove("targetelements");
  }
  if (o.targetelements) {
    params.set_int("targetelements", *o.targetelements);
    params.remove("epsilon");
  }
  if (o.seed && declared_param(integrator_registry().info(canonical_integrator(integrator.name)),
                               "seed"))
    params.set_int("seed", *o.seed);
}

void apply_param_overrides(SceneDescription& d, const std::vector<ParamOverride>& overrides) {
  const PluginInfo* integrator = integrator_registry().info(canonical_integrator(d.integrator.name));
  const PluginInfo* oracle = oracle_of(d.integrator);
  const PluginInfo* sampler = sampler_registry().info(d.sampler.name.empty() ? kDefaultSampler : d.sampler.name);
  for (const ParamOverride& o : overrides) {
    Parameter p = parse_cli_parameter(o.declaration, o.values);
    bool to_integrator = declared_param(integrator, p.name) || declared_param(oracle, p.name);
    bool to_sampler = declared_param(sampler, p.name) || !to_integrator;
    if (to_integrator) d.integrator.params.set(p);
    if (to_sampler) d.sampler.params.set(p);
  }
}

}  // namespace entropic

// Command-line overrides of scene settings, applied to the parsed description before any
// plugin is created (so plugins never read global options).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "parser/scene_description.h"

namespace entropic {

// `--param "type name" value...` as the command line gave it.
struct ParamOverride {
  std::string declaration;  // "float threshold"
  std::vector<std::string> values;
  bool operator==(const ParamOverride&) const = default;
};

struct SceneOverrides {
  std::optional<int> spp;
  std::optional<int> seed;
  std::optional<std::array<int, 2>> resolution;
  std::optional<std::array<float, 4>> cropwindow;
  std::optional<std::string> outfile;
  bool quick = false;  // a quarter of the resolution per axis, 1/16 of the samples

  // Another sampler plugin. Parameters the new plugin declares with the same type survive
  // (seed, randomization between halton and sobol, ...), the others are dropped, and the
  // sample count carries over (pixelsamples, xsamples x ysamples, the adaptive targetspp).
  std::optional<std::string> sampler;
  // The adaptive sampler's "string criterion", "string scheme", "float threshold" and
  // "float targetspp" (a threshold replaces the target and vice versa). A new criterion drops
  // the parameters that were forwarded to the old one and that the new one does not declare.
  std::optional<std::string> criterion, scheme;
  std::optional<float> threshold, targetspp;
  // --param: applied last, as given, to the sampler and/or the integrator, whichever
  // declares the name (the radiosity integrator's oracle counts as the integrator); to the
  // sampler if neither does, which then reports the unknown parameter.
  std::vector<ParamOverride> params;
  bool maps = false;  // the film's "bool writemaps": sampling-density and criterion maps
  bool diffuse_only = false;  // SceneDescription::diffuse_only

  // Another integrator plugin: parameters the new one declares with the same type survive.
  std::optional<std::string> integrator;
  // The radiosity integrator's "string solver", "string oracle", oracle "integer lines",
  // "integer rays", "float epsilon" and "integer targetelements" (epsilon and targetelements
  // replace each other). A new oracle drops the parameters forwarded to the old one that it
  // does not declare.
  std::optional<std::string> solver, oracle;
  std::optional<int> lines, rays, targetelements;
  std::optional<float> epsilon;

  bool operator==(const SceneOverrides&) const = default;
};

// Throws SceneError if an override is out of range or does not apply to the scene's sampler.
void apply_overrides(SceneDescription& description, const SceneOverrides& overrides);

// The sampler's samples per pixel as the description asks for them (for messages); for the
// adaptive sampler its targetspp, rounded (0 if it refines to a threshold instead).
int requested_spp(const SceneDescription& description);

}  // namespace entropic

// A regression suite: scenes rendered with given settings and compared with stored reference
// images under pass bounds, read from a TOML file (README "Regression suites").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "builder/overrides.h"

namespace entropic {

// Pass bounds on a case's metrics (image/metrics.h), any subset of them.
struct Bounds {
  std::optional<double> psnr_p_min;        // PSNRp at least (dB)
  std::optional<double> rmse_p_max;        // RMSEp at most (8-bit)
  std::optional<double> mse_relative_max;  // linear relative MSE at most
  std::optional<double> mean_bias_max;     // |mean-luminance bias| at most (0.01 = 1%)
};

struct SuiteCase {
  std::string name;       // letters, digits, '.', '_' and '-' (it names the report's files)
  std::string scene;      // resolved against the suite file's folder
  std::string reference;  // likewise
  SceneOverrides overrides;  // everything but the seed, which `seeds` gives
  // One render per seed, metrics averaged; empty: one render with the scene's own seed.
  std::vector<int> seeds;
  Bounds bounds;
  // How --update-references renders the reference: the case's scene and resolution with these
  // settings (the case's sampler, integrator and the rest are not inherited).
  SceneOverrides reference_overrides;
  // Whether the suite gives reference_render at all: without it the reference is made
  // elsewhere (by hand, or by another suite over the same references) and left alone.
  bool renders_reference = false;
  int line = 0;  // the case's [[case]] line in the suite file, for messages
};

struct Suite {
  std::string path;
  std::vector<SuiteCase> cases;
};

// Reads and checks a suite file: root keys are defaults for every case, each [[case]] table
// a case. Throws SceneError "suite.toml:LINE: error: ..." for a TOML syntax error, an unknown
// key (listing the valid ones), a value of the wrong type or range, a missing name, scene or
// reference, or a name used twice.
Suite read_suite(const std::string& path);

}  // namespace entropic

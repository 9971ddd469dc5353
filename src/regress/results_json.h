// The JSON file of a suite run, with every number it measured (README "Regression suites").
#pragma once

#include <nlohmann/json.hpp>

#include "regress/results.h"

namespace entropic {

// {"suite", "seconds", "summary": {cases, passed, failed, errors}, "cases": [{name, status
// ("pass", "fail", "error"), scene, reference, message, seconds, width, height, spp,
// adaptive, metrics (mean over runs, as `entropic diff --json`), bounds: [{metric, key,
// at_least, limit, value, passed}], runs: [{seed, seconds, spp, metrics}]}]}. Infinite
// metrics (identical images) are null.
nlohmann::json results_json(const SuiteResult& result);

}  // namespace entropic

// `entropic regress SUITE`: render a suite of scenes against their references, judge them by
// their bounds, and report; `entropic regress --compare A.json B.json` compares two runs.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace entropic {

// Adds the "regress" subcommand; `run` is set to the function that executes it, which returns
// 1 when a case fails or errs (0 otherwise) and throws SceneError for a bad suite file.
CLI::App* add_regress_command(CLI::App& app, std::function<int()>& run);

}  // namespace entropic

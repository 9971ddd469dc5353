// `entropic complexity SCENE`: the scene complexity measures of thesis §2.6 from global lines
// (see complexity/scene_complexity.h), printed and optionally written as JSON.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace entropic {

CLI::App* add_complexity_command(CLI::App& app, std::function<int()>& run);

}  // namespace entropic

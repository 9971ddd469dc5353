// The command-line options for scenes whose importer makes the camera or tessellates curves
// (`entropic render scene.mgf`, `entropic convert scene.mgf`): --lookat, --fov,
// --mgf-divisions, --mgf-strict and --onesided. They reach the importer through the parser
// (parser/scene_importer.h).
#pragma once

#include <CLI/CLI.hpp>

#include "parser/scene_importer.h"

namespace entropic {

// Adds the options to `command`; parsing them fills `options`, which must outlive `command`.
void add_import_options(CLI::App* command, ImportOptions& options);

}  // namespace entropic

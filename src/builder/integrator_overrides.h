// The integrator's command-line overrides (--integrator and the radiosity flags) and the
// routing of --param to the plugins that declare each name.
#pragma once

#include "builder/overrides.h"

namespace entropic {

// Throws SceneError for a radiosity flag when the integrator is not radiosity, or values out
// of range.
void apply_integrator_overrides(SceneEntity& integrator, const SceneOverrides& overrides);
void apply_param_overrides(SceneDescription& description, const std::vector<ParamOverride>& params);

}  // namespace entropic

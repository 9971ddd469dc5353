// The homogeneous medium, for plugins that imply one (the "subsurface" material's interior).
#pragma once

#include <memory>

#include "media/medium.h"
#include "media/medium_params.h"

namespace entropic {

std::shared_ptr<const Medium> make_homogeneous_medium(const Coefficients& c, const RGB& Le);

}  // namespace entropic

// The automatic exposure of an MGF file rendered on its own (no pbrt file sets the film):
// MGF luminaires are photometric and rooms range from dim to floodlit, so a fixed exposure
// clips some and leaves others black.
#pragma once

#include <optional>

#include "mgf/mgf_reader.h"

namespace entropic {

// The mean radiance of the scene's surfaces if it were a closed room in equilibrium (the
// ambient term of progressive radiosity): the emitted power Phi spread over the total area A
// and multiplied by the interreflections 1 / (1 - rho), rho the area-weighted mean albedo:
//   L = Phi / (pi A (1 - rho)).
// Nullopt when nothing emits.
std::optional<double> mgf_mean_radiance(const MgfScene& scene);

// The film's ISO that shows that mean radiance as 18% grey (the photographic middle grey):
// iso = 100 * 0.18 / L, pbrt-v4's imaging ratio being iso / 100.
std::optional<double> mgf_auto_iso(const MgfScene& scene);

}  // namespace entropic

// "spectral": pbrt-v4's film that also writes radiance in wavelength buckets. entropic renders
// RGB, not spectra, so it is the rgb film with a warning; the bucket parameters are checked
// as pbrt-v4 takes them and have no other effect.
#include "film/film.h"

namespace entropic {
namespace {

std::shared_ptr<Film> create_spectral_film(const ParamDict& params, const FilmContext& ctx) {
  int buckets = params.get_int("nbuckets", 16);
  if (buckets < 1) throw_error(params.find("nbuckets")->loc, "nbuckets must be at least 1, got {}", buckets);
  float lo = params.get_float("lambdamin", 360), hi = params.get_float("lambdamax", 830);
  if (!(lo > 0 && lo < hi))
    throw_error(params.loc(), "lambdamin and lambdamax need 0 < lambdamin < lambdamax, got {} and {}",
                lo, hi);
  warn(params.loc(), "film 'spectral' is rendered as an rgb film: entropic renders RGB, so no "
                     "wavelength buckets are written");
  return create_rgb_film(params, ctx);
}

const Registrar kRegistrar(
    film_registry(),
    PluginInfo{"", "spectral",
               "pbrt-v4's spectral film, rendered as the rgb film (RGB only; a warning says so)",
               rgb_film_params({{"nbuckets", "integer", "16", "pbrt-v4's wavelength buckets; not written here"},
                                {"lambdamin", "float", "360", "shortest bucketed wavelength (nm)"},
                                {"lambdamax", "float", "830", "longest bucketed wavelength (nm)"}})},
    create_spectral_film);

}  // namespace
}  // namespace entropic

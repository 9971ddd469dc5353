// "gbuffer": pbrt-v4's film that also writes geometric channels (albedo, position, normals,
// depth derivatives, variance) for denoisers. entropic writes its colour only, as the rgb film,
// with a warning that names what is missing; the coordinate-system parameter is checked as
// pbrt-v4 takes it.
#include "film/film.h"

namespace entropic {
namespace {

std::shared_ptr<Film> create_gbuffer_film(const ParamDict& params, const FilmContext& ctx) {
  std::string space = params.get_string("coordinatesystem", "camera");
  if (space != "camera" && space != "world")
    throw_error(params.find("coordinatesystem")->loc,
                "coordinatesystem '{}' is unknown; available: camera, world", space);
  warn(params.loc(), "film 'gbuffer' is rendered as an rgb film: its albedo, position, normal "
                     "and variance channels are not written");
  return create_rgb_film(params, ctx);
}

const Registrar kRegistrar(
    film_registry(),
    PluginInfo{"", "gbuffer",
               "pbrt-v4's gbuffer film, rendered as the rgb film (colour only; a warning says so)",
               rgb_film_params({{"coordinatesystem", "string", "camera",
                                 "space of pbrt-v4's position and normal channels (camera, "
                                 "world); not written here"}})},
    create_gbuffer_film);

}  // namespace
}  // namespace entropic

// "nanovdb": pbrt-v4 reads OpenVDB/NanoVDB volumes (.nvdb). Debian 12 packages NanoVDB's
// headers (libnanovdb-dev), but entropic does not read .nvdb files yet: the plugin is listed so
// that such scenes stop with a message that says so instead of "unknown medium".
#include "media/medium.h"

namespace entropic {
namespace {

const Registrar kRegistrar(
    medium_registry(),
    PluginInfo{"", "nanovdb", "NanoVDB volume (not supported yet: an error)",
               {{"filename", "string", "", "the .nvdb file"}}},
    [](const ParamDict& params, const MediumContext&) -> std::shared_ptr<const Medium> {
      throw_error(params.loc(),
                  "medium 'nanovdb' is not supported: entropic does not read NanoVDB (.nvdb) "
                  "volumes yet; convert the volume to a \"uniformgrid\" density grid");
    });

}  // namespace
}  // namespace entropic

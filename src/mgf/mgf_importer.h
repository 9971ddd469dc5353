// The MGF importer: `Include "x.mgf"`, `Import "x.mgf"` and `entropic render x.mgf` read MGF
// through it (it registers itself for ".mgf" with the parser's importer hook).
#pragma once

#include <optional>
#include <string>

#include "core/math.h"
#include "mgf/mgf_reader.h"
#include "parser/parser_target.h"
#include "parser/scene_importer.h"

namespace entropic {

// Reads `path` and calls `target` for it: per mesh, AttributeBegin, AreaLightSource (emitters),
// Material, Shape "trianglemesh", AttributeEnd. As the main file (`loc` without a position) it
// first sets the camera (options.look_at, else default_mgf_view; options.fov), the film (the
// automatic exposure of mgf_auto_iso; a warning when the image would be black) and calls
// WorldBegin. options.curve_divisions replaces MgfOptions' default.
void import_mgf(const std::string& path, ParserTarget& target, const FileLoc& loc,
                const ImportOptions& options);

// The directives for an MGF scene already read; `onesided` makes every surface one-sided, as
// `sides 1` does.
void emit_mgf_scene(const MgfScene& scene, bool onesided, ParserTarget& target);
// A perspective camera: Scale -1 1 1 then pbrt's LookAt (MGF is right-handed; the scale, in
// camera space, keeps the image unmirrored), and the "fov" parameter.
void emit_mgf_camera(const ImportOptions::LookAt& view, float fov, ParserTarget& target,
                     const FileLoc& loc);

}  // namespace entropic

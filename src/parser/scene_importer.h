// Scene files in formats other than pbrt's (MGF, ...): an importer registered for a file
// extension reads such a file into the parser target, as the main file or in place of an
// Include/Import. Files with any other extension are read as pbrt.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/math.h"

namespace entropic {

class ParserTarget;

// What the caller (the command line) tells importers of formats that carry no camera or only
// curved primitives, such as MGF. The parser hands it to every importer it calls; pbrt files
// ignore it.
struct ImportOptions {
  struct LookAt {
    Point3 eye, look;
    Vec3 up;
  };
  std::optional<LookAt> look_at;       // replaces the importer's default view of a main file
  std::optional<float> fov;            // degrees
  std::optional<int> curve_divisions;  // facets per quarter circle of curved primitives
  bool strict = false;    // unknown entities and impossible values are errors, not warnings
  bool onesided = false;  // every surface invisible from its back (RenderPark's default)
};

// `loc` is where the file was named (an Include/Import directive, or no position for the
// main file); `path` is resolved already.
using SceneImporter = std::function<void(const std::string& path, ParserTarget& target,
                                         const FileLoc& loc, const ImportOptions& options)>;

// `extension` with its dot, lower case: ".mgf". Replaces an earlier importer for it.
void register_scene_importer(const std::string& extension, SceneImporter importer);

// The importer for `path`'s extension (case-insensitive), or null if the file is pbrt. A known
// foreign format with no importer registered is a SceneError at `loc`.
const SceneImporter* find_scene_importer(const std::string& path, const FileLoc& loc);

}  // namespace entropic

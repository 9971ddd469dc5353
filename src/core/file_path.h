// File names in scene files resolve against the main scene file's folder, as in pbrt-v4; and
// the temporary names that output files are written under before they are renamed.
#pragma once

#include <string>

namespace entropic {

// `name` itself if it is absolute or the directory is empty, otherwise directory/name.
std::string resolve_path(const std::string& search_directory, const std::string& name);

// "dir/stem.tmp-<pid>.ext" for "dir/stem.ext": in the same folder, so that renaming it onto
// `path` is atomic, and with the extension last, for libraries that pick the format by it.
std::string temporary_path(const std::string& path);

}  // namespace entropic

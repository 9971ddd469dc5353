// File names in scene files resolve against the main scene file's folder, as in pbrt-v4; input
// files are read whole, with one message for each way that can fail; and output files are
// written under temporary names before they are renamed.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace entropic {

// `name` itself if it is absolute or the directory is empty, otherwise directory/name.
std::string resolve_path(const std::string& search_directory, const std::string& name);

// Why a file could not be read; what() is the reason alone ("No such file or directory", "it
// is a directory", ...), for the caller to say which file it wanted and where.
class FileReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole contents of the file in one read (scene and mesh files run to gigabytes),
// decompressed when its name ends in ".gz", as pbrt-v4 does for scene and PLY files.
std::string read_file(const std::string& path);
// The input files this process has read, each once, sorted: read_file() records each (scene
// files, includes, MGF, PLY and spectrum files), the image and NanoVDB readers call
// note_input_file(). They are what a tile's scene fingerprint covers (`entropic render --tile`).
void note_input_file(const std::string& path);
std::vector<std::string> input_files();

// "dir/stem.tmp-<pid>.ext" for "dir/stem.ext": in the same folder, so that renaming it onto
// `path` is atomic, and with the extension last, for libraries that pick the format by it.
std::string temporary_path(const std::string& path);

// Writes `text` to `path` under temporary_path() and renames it, so that a failed write leaves
// no partial file. Throws std::runtime_error ("cannot write '<path>': reason").
void write_text_file(const std::string& path, const std::string& text);

// Throws std::runtime_error ("cannot write '<path>': the folder ... does not exist / is not
// writable") before long work whose result goes to `path`.
void check_folder_writable(const std::string& path);

}  // namespace entropic

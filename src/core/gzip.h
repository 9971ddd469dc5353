// gzip-compressed input, which pbrt-v4 reads for scene and PLY files ("scene.pbrt.gz",
// "mesh.ply.gz"): decompressed whole with zlib, as the readers take whole files.
#pragma once

#include <string>
#include <string_view>

namespace entropic {

// True for names ending in ".gz", the files pbrt-v4 decompresses.
bool is_gzip_name(std::string_view path);

// The decompressed contents of one or more concatenated gzip members. Throws FileReadError
// with the reason (not gzip data, corrupt or truncated, larger than this machine's memory).
std::string gunzip(std::string_view compressed);

}  // namespace entropic

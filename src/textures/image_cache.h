// Texture images by file, decoded once and shared by every texture that names the same file
// with the same encoding.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "image/image.h"

namespace entropic {

// How the integer values of an 8- or 16-bit file map to linear values (pbrt-v4's "encoding").
// Float files (EXR, HDR, PFM) are linear and ignore it.
struct ImageEncoding {
  enum class Kind { SRGB, Linear, Gamma } kind = Kind::SRGB;
  float gamma = 1;
  bool operator==(const ImageEncoding&) const = default;
};

// Parses "sRGB", "linear" or "gamma <value>"; nullopt for anything else.
std::optional<ImageEncoding> parse_image_encoding(const std::string& text);

// The image at `path` decoded with `encoding`. Images stay cached while a texture holds them.
// Throws std::runtime_error if the file cannot be read. NaN and infinite texels become 0,
// with a warning at `requested_at` when the file is first read.
std::shared_ptr<const Image> cached_texture_image(const std::string& path,
                                                  ImageEncoding encoding,
                                                  const FileLoc& requested_at);

}  // namespace entropic

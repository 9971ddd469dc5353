#pragma once
// Opening image files for reading through OpenImageIO.
#include <memory>
#include <string>

#include <OpenImageIO/imageio.h>

namespace entropic {

// The open reader for `path`, chosen by its extension alone. Throws std::runtime_error
// ("cannot read image ...") when no reader takes the extension or the file.
std::unique_ptr<OIIO::ImageInput> open_image_input(const std::string& path);

// Whether an integer file's metadata (oiio:ColorSpace) calls its values linear rather than sRGB.
bool is_linear_colorspace(const OIIO::ImageSpec& spec);

}  // namespace entropic

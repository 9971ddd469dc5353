#pragma once
// A bounds check of OpenEXR headers before OpenEXR reads them.
#include <string>

namespace entropic {

// Throws std::runtime_error when an attribute in the header(s) of the OpenEXR file at `path`
// claims more bytes than the file holds, or when a standard attribute (channels, dataWindow,
// tiles, ...) has another type or size than OpenEXR's, or an empty window or tile. OpenEXR 3.1
// allocates an attribute's claimed size before reading it, so a few-kilobyte file could
// otherwise ask for gigabytes. Files that are
// not OpenEXR (no magic number) and headers that end early are left to OpenEXR's own errors.
void check_exr_header(const std::string& path);

}  // namespace entropic

#include "textures/image_cache.h"

#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "image/image_input.h"

namespace entropic {

std::optional<ImageEncoding> parse_image_encoding(const std::string& text) {
  if (text == "sRGB") return ImageEncoding{};
  if (text == "linear") return ImageEncoding{ImageEncoding::Kind::Linear, 1};
  const std::string prefix = "gamma ";
  if (text.rfind(prefix, 0) != 0) return std::nullopt;
  float gamma = 0;
  const char* first = text.data() + prefix.size();
  const char* last = text.data() + text.size();
  auto [end, ec] = std::from_chars(first, last, gamma);
  if (ec != std::errc() || end != last || !(gamma > 0)) return std::nullopt;
  return ImageEncoding{ImageEncoding::Kind::Gamma, gamma};
}

namespace {

// What read_image() did to the file's values: integer files are decoded from sRGB unless
// their metadata calls them linear, and alpha never is.
struct FileDecoding {
  bool integer = false;
  bool srgb_decoded = false;
  int alpha = -1;
};

FileDecoding file_decoding(const std::string& path) {
  auto in = open_image_input(path);  // read_image() has opened it already
  const OIIO::ImageSpec& spec = in->spec();
  bool linear = is_linear_colorspace(spec);
  bool integer = !spec.format.is_floating_point();
  return {integer, integer && !linear, spec.alpha_channel};
}

// Re-interprets the integer file values with `encoding` instead of what read_image() assumed.
void reencode(Image& image, const FileDecoding& decoding, ImageEncoding encoding) {
  const int nch = image.channel_count();
  std::vector<float>& data = image.data();
  for (size_t i = 0; i < data.size(); ++i) {
    if (int(i % nch) == decoding.alpha) continue;
    float stored = decoding.srgb_decoded ? srgb_encode(data[i]) : data[i];  // file value / max
    data[i] = encoding.kind == ImageEncoding::Kind::Linear ? stored
                                                           : std::pow(stored, encoding.gamma);
  }
}

Image load(const std::string& path, ImageEncoding encoding, const FileLoc& requested_at) {
  Image image = read_image(path);
  if (encoding.kind != ImageEncoding::Kind::SRGB) {
    FileDecoding decoding = file_decoding(path);
    if (decoding.integer) reencode(image, decoding, encoding);
  }
  warn_non_finite_texels(image, path, requested_at);
  return image;
}

}  // namespace

std::shared_ptr<const Image> cached_texture_image(const std::string& path,
                                                  ImageEncoding encoding,
                                                  const FileLoc& requested_at) {
  using Key = std::tuple<std::string, ImageEncoding::Kind, float>;
  static std::mutex mutex;
  static std::map<Key, std::weak_ptr<const Image>> cache;
  Key key{path, encoding.kind, encoding.gamma};
  std::lock_guard lock(mutex);
  if (auto image = cache[key].lock()) return image;
  auto image = std::make_shared<const Image>(load(path, encoding, requested_at));
  cache[key] = image;
  return image;
}

}  // namespace entropic

#include "textures/image_cache.h"

#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>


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

// Re-interprets the integer file values with `encoding` instead of what read_image() assumed.
void reencode(Image& image, const ImageFileDecoding& decoding, ImageEncoding encoding) {
  const int nch = image.channel_count();
  std::vector<float>& data = image.data();
  for (size_t i = 0; i < data.size(); ++i) {
    if (int(i % nch) == decoding.alpha_channel) continue;
    float stored = decoding.srgb_decoded ? srgb_encode(data[i]) : data[i];  // file value / max
    data[i] = encoding.kind == ImageEncoding::Kind::Linear ? stored
                                                           : std::pow(stored, encoding.gamma);
  }
}

Image load(const std::string& path, ImageEncoding encoding, const FileLoc& requested_at) {
  ImageFileDecoding decoding;
  Image image = read_image(path, &decoding);
  if (encoding.kind != ImageEncoding::Kind::SRGB && decoding.integer)
    reencode(image, decoding, encoding);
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

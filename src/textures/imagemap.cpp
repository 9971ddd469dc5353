// "imagemap": an image file looked up at (s, t) of a 2D mapping. As in pbrt-v4, t = 0 is the
// bottom row of the image. Float textures read the first channel (red), spectrum textures the
// first three (grey for one-channel images).
//
// entropic tracks no ray differentials, so there is no footprint to filter over: "point" and
// "bilinear" are exact; "trilinear" and "ewa" (pbrt's MIP-map filters) fall back to bilinear
// with a warning and "maxanisotropy" is accepted but has no effect.
#include <cmath>

#include "core/file_path.h"
#include "textures/image_cache.h"
#include "textures/texture.h"
#include "textures/texture_mapping.h"

namespace entropic {
namespace {

enum class Wrap { Repeat, Black, Clamp };

class ImageTexture final : public Texture {
 public:
  struct Options {
    bool bilinear = true;
    Wrap wrap = Wrap::Repeat;
    float scale = 1;
    bool invert = false;
    bool single_channel = false;  // a float texture
  };

  ImageTexture(TextureMapping2D mapping, std::shared_ptr<const Image> image, Options options)
      : mapping_(mapping), image_(std::move(image)), options_(options) {}

  RGB evaluate(const TextureEvalContext& ctx) const override {
    Point2 st = mapping_.map(ctx);
    st.y = 1 - st.y;
    RGB v = (options_.bilinear ? bilinear(st) : nearest(st)) * options_.scale;
    if (options_.single_channel)  // pbrt-v4 clamps only inverted float textures
      return options_.invert ? RGB(std::max(0.0f, 1 - v.r)) : v;
    return clamp_zero(options_.invert ? RGB(1) - v : v);
  }

 private:
  // The texel at integer coordinates after wrapping; black outside for Wrap::Black.
  RGB texel(int x, int y) const {
    const int w = image_->width(), h = image_->height();
    switch (options_.wrap) {
      case Wrap::Repeat:
        x = ((x % w) + w) % w;
        y = ((y % h) + h) % h;
        break;
      case Wrap::Clamp:
        x = std::clamp(x, 0, w - 1);
        y = std::clamp(y, 0, h - 1);
        break;
      case Wrap::Black:
        if (x < 0 || x >= w || y < 0 || y >= h) return RGB(0);
        break;
    }
    return options_.single_channel ? RGB(image_->at(x, y, 0)) : image_->rgb_at(x, y);
  }

  static int floor_to_int(float v) {
    return static_cast<int>(std::clamp(std::floor(v), -2e9f, 2e9f));
  }

  RGB nearest(Point2 st) const {
    return texel(floor_to_int(st.x * image_->width()), floor_to_int(st.y * image_->height()));
  }

  // Texel centres sit at half-integer coordinates, so the four nearest are blended.
  RGB bilinear(Point2 st) const {
    float x = st.x * image_->width() - 0.5f, y = st.y * image_->height() - 0.5f;
    float fx = std::floor(x), fy = std::floor(y);
    int x0 = floor_to_int(x), y0 = floor_to_int(y);
    float dx = x - fx, dy = y - fy;
    return texel(x0, y0) * ((1 - dx) * (1 - dy)) + texel(x0 + 1, y0) * (dx * (1 - dy)) +
           texel(x0, y0 + 1) * ((1 - dx) * dy) + texel(x0 + 1, y0 + 1) * (dx * dy);
  }

  TextureMapping2D mapping_;
  std::shared_ptr<const Image> image_;
  Options options_;
};

const Parameter& required(const ParamDict& params, const std::string& name) {
  const Parameter* p = params.find(name);
  if (!p) throw_error(params.loc(), "imagemap needs \"string {}\"", name);
  return *p;
}

bool read_filter(const ParamDict& params) {
  std::string filter = params.get_string("filter", "bilinear");
  float max_anisotropy = params.get_float("maxanisotropy", 8);
  if (!(max_anisotropy >= 1))
    throw_error(params.find("maxanisotropy")->loc, "maxanisotropy must be at least 1");
  if (filter == "point") return false;
  if (filter == "bilinear") return true;
  if (filter == "trilinear" || filter == "ewa") {
    warn(params.find("filter")->loc,
         "filter '{}' needs ray differentials, which entropic does not track; using bilinear",
         filter);
    return true;
  }
  throw_error(params.find("filter")->loc,
              "unknown imagemap filter '{}'; expected point, bilinear, trilinear or ewa", filter);
}

Wrap read_wrap(const ParamDict& params) {
  std::string wrap = params.get_string("wrap", "repeat");
  if (wrap == "repeat") return Wrap::Repeat;
  if (wrap == "black") return Wrap::Black;
  if (wrap == "clamp") return Wrap::Clamp;
  throw_error(params.find("wrap")->loc, "unknown wrap mode '{}'; expected repeat, black or clamp",
              wrap);
}

const Registrar kRegistrar(
    texture_registry(),
    PluginInfo{
        "", "imagemap", "An image file mapped onto the surface",
        concat_specs(
            {{"filename", "string", "", "the image (any format OpenImageIO reads)"},
             {"filter", "string", "bilinear", "point or bilinear (trilinear, ewa: bilinear)"},
             {"maxanisotropy", "float", "8", "accepted for pbrt-v4 compatibility; no effect"},
             {"wrap", "string", "repeat", "repeat, black or clamp"},
             {"scale", "float", "1", "multiplies the looked-up value"},
             {"invert", "bool", "false", "returns 1 - value"},
             {"encoding", "string", "sRGB",
              "sRGB, linear or \"gamma <g>\": how integer (8/16-bit) files are decoded"}},
            TextureMapping2D::param_specs())},
    [](const ParamDict& params, const TextureContext& ctx) -> std::shared_ptr<const Texture> {
      const Parameter& file_param = required(params, "filename");
      std::string filename = params.get_string("filename", "");
      ImageTexture::Options options;
      options.bilinear = read_filter(params);
      options.wrap = read_wrap(params);
      options.scale = params.get_float("scale", 1);
      options.invert = params.get_bool("invert", false);
      options.single_channel = ctx.type == TextureType::Float;
      std::string encoding_text = params.get_string("encoding", "sRGB");
      std::optional<ImageEncoding> encoding = parse_image_encoding(encoding_text);
      if (!encoding)
        throw_error(params.find("encoding")->loc,
                    "unknown encoding '{}'; expected sRGB, linear or \"gamma <value>\"",
                    encoding_text);
      TextureMapping2D mapping = TextureMapping2D::from_params(params, ctx);
      std::shared_ptr<const Image> image;
      try {
        image = cached_texture_image(resolve_path(ctx.search_directory, filename), *encoding,
                                     file_param.loc);
      } catch (const std::runtime_error& e) {
        throw_error(file_param.loc, "{}", e.what());
      }
      if (image->width() == 0 || image->height() == 0)
        throw_error(file_param.loc, "image '{}' is empty", filename);
      return std::make_shared<ImageTexture>(mapping, std::move(image), options);
    });

}  // namespace
}  // namespace entropic

#include "image/image.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <sys/statvfs.h>

#include "core/file_path.h"
#include "core/memory.h"
#include "image/exr_header.h"
#include "image/image_input.h"

namespace entropic {

Image::Image(int width, int height, std::vector<std::string> channels)
    : width_(width), height_(height), channels_(std::move(channels)) {
  if (width < 0 || height < 0 || channels_.empty())
    throw std::invalid_argument(fmt::format("invalid image shape {}x{} with {} channels", width,
                                            height, channels_.size()));
  data_.assign(size_t(width) * height * channels_.size(), 0.0f);
}

int Image::channel_index(const std::string& name) const {
  for (size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i] == name) return int(i);
  return -1;
}

RGB Image::rgb_at(int x, int y) const {
  if (channel_count() < 3) return RGB(at(x, y, 0));
  return {at(x, y, 0), at(x, y, 1), at(x, y, 2)};
}

void Image::set_rgb(int x, int y, const RGB& c) {
  if (channel_count() < 3) {
    at(x, y, 0) = c.luminance();
    return;
  }
  at(x, y, 0) = c.r;
  at(x, y, 1) = c.g;
  at(x, y, 2) = c.b;
}

float srgb_encode(float linear) {
  if (linear <= 0.0031308f) return 12.92f * linear;
  return 1.055f * std::pow(linear, 1 / 2.4f) - 0.055f;
}

float srgb_encode_slope(float linear) {
  if (!(linear > 0)) return 0;
  if (linear <= 0.0031308f) return 12.92f;
  return 1.055f / 2.4f * std::pow(linear, 1 / 2.4f - 1);
}

float srgb_decode(float encoded) {
  if (encoded <= 0.04045f) return encoded / 12.92f;
  return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

uint8_t to_display_8bit(float linear) {
  float v = srgb_encode(linear);
  if (!(v > 0)) return 0;  // also NaN
  if (v >= 1) return 255;
  return uint8_t(std::lround(v * 255));
}

bool is_linear_colorspace(const OIIO::ImageSpec& spec) {
  std::string cs = spec.get_string_attribute("oiio:ColorSpace");
  for (char& ch : cs) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return cs == "linear" || cs == "scene_linear" || cs == "lin_srgb";
}

namespace {

// ".exr" for "a/B.EXR": extensions name formats whatever their case.
std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

// Integer files are read as 16 bits (OIIO widens 8-bit values exactly: k -> 257 k), so one
// table decodes every integer depth without a pow() per value (32-bit integer files, which
// hardly exist, keep 16 bits of precision).
const std::array<float, 65536>& srgb_decode_table16() {
  static const std::array<float, 65536> table = [] {
    std::array<float, 65536> t;
    for (size_t i = 0; i < t.size(); ++i) t[i] = srgb_decode(float(i) / 65535.0f);
    return t;
  }();
  return table;
}

[[noreturn]] void throw_io_error(const std::string& what, const std::string& path,
                                 const std::string& message) {
  throw std::runtime_error(fmt::format("cannot {} image '{}': {}", what, path,
                                       message.empty() ? "unknown error" : message));
}

}  // namespace

void check_image_writable(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw_io_error("write", path, fmt::format("the folder '{}' does not exist", folder.string()));
  if (access(folder.c_str(), W_OK) != 0)
    throw_io_error("write", path, fmt::format("the folder '{}' is not writable", folder.string()));
  if (!OIIO::ImageOutput::create(path))
    throw_io_error("write", path,
                   fmt::format("no image format is known for the extension '{}'",
                               std::filesystem::path(path).extension().string()));
}

double estimated_image_bytes(const std::string& path, int width, int height, int channels) {
  return double(width) * height * channels * (lowercase_extension(path) == ".exr" ? 4 : 1);
}

void check_free_space(const std::vector<PlannedImage>& images) {
  struct FileSystem {
    double free_bytes = 0, planned_bytes = 0;
    std::vector<const PlannedImage*> images;
  };
  std::map<unsigned long, FileSystem> file_systems;  // by statvfs's file-system id
  for (const PlannedImage& image : images) {
    std::filesystem::path folder = std::filesystem::path(image.path).parent_path();
    if (folder.empty()) folder = ".";
    struct statvfs fs;
    if (statvfs(folder.c_str(), &fs) != 0) continue;  // unknown: the write will say what is wrong
    FileSystem& on = file_systems[fs.f_fsid];
    on.free_bytes = double(fs.f_bavail) * double(fs.f_frsize);
    on.planned_bytes += image.bytes;
    on.images.push_back(&image);
    if (on.planned_bytes <= on.free_bytes) continue;
    auto size = [](double b) {
      constexpr double kMiB = double(1 << 20), kGiB = double(1 << 30);
      return b < kGiB ? fmt::format("{:.1f} MiB", b / kMiB) : fmt::format("{:.1f} GiB", b / kGiB);
    };
    std::string others;
    for (size_t i = 0; i + 1 < on.images.size(); ++i)
      others += fmt::format("{}'{}'", i == 0 ? "" : ", ", on.images[i]->path);
    const std::string need =
        others.empty() ? fmt::format("it needs about {}", size(on.planned_bytes))
                       : fmt::format("with {} on the same file system it needs about {}", others,
                                     size(on.planned_bytes));
    throw_io_error("write", image.path,
                   fmt::format("{} and the folder '{}' has {} free", need, folder.string(),
                               size(on.free_bytes)));
  }
}

void warn_non_finite_texels(Image& image, const std::string& path, const FileLoc& requested_at) {
  size_t count = 0;
  for (float& v : image.data())
    if (!std::isfinite(v)) {
      v = 0;
      ++count;
    }
  if (count > 0)
    warn(requested_at, "image '{}' has {} NaN or infinite values (of {}); they are taken as 0",
         path, count, image.data().size());
}

std::unique_ptr<OIIO::ImageInput> open_image_input(const std::string& path) {
  // OpenEXR files through OpenEXR's C core library, which checks every attribute against its
  // declared size (the C++ reader parses a channel list past its size and allocates from
  // whatever follows), and attribute sizes checked against the file first, since even the core
  // library allocates an opaque attribute's claimed size before reading it.
  static const bool exr_core = OIIO::attribute("openexr:core", 1);
  (void)exr_core;
  check_exr_header(path);
  // The reader the extension names, and only that one, as pbrt-v4 chooses readers. (OpenImageIO's
  // ImageInput::open offers a file its reader rejects to every other format plugin in turn: a
  // slow, surprising path whose messages name the last plugin tried.)
  // Given a format name (here the extension) rather than a file, create() checks nothing more.
  std::error_code ec;  // (the throwing form throws for a name the file system cannot take)
  if (std::filesystem::is_directory(path, ec)) throw_io_error("read", path, "it is a directory");
  std::string extension = lowercase_extension(path);
  if (extension.size() < 2)
    throw_io_error("read", path, "its name has no extension, which chooses the image reader");
  auto in = OIIO::ImageInput::create(extension.substr(1));
  if (!in)
    throw_io_error("read", path,
                   "no image reader takes the extension '" +
                       std::filesystem::path(path).extension().string() + "'");
  OIIO::ImageSpec spec;
  if (!in->open(path, spec)) throw_io_error("read", path, in->geterror());
  return in;
}

namespace {

// Whether the file's pixels are already `type` throughout, so that read_pixels needs no buffer
// of them in the file's own formats.
bool reads_as_is(const OIIO::ImageSpec& spec, OIIO::TypeDesc type) {
  return spec.channelformats.empty() && spec.format == type;
}

// Reads every pixel as `type`, channels interleaved. OpenImageIO's read_image converts from the
// file's formats through a buffer of about 64 MB whatever the image's size (its read_scanlines
// chunks), which under AddressSanitizer is most of a small texture's cost; so the file's own
// formats are read as they are and converted here with OpenImageIO's own conversions (the
// same values), allocating only the image's bytes.
void read_pixels(OIIO::ImageInput& in, const std::string& path, OIIO::TypeDesc type, void* out) {
  const OIIO::ImageSpec& spec = in.spec();
  const int nch = spec.nchannels;
  if (reads_as_is(spec, type)) {
    if (!in.read_image(0, 0, 0, nch, type, out)) throw_io_error("read", path, in.geterror());
    return;
  }
  std::vector<std::byte> native(spec.image_bytes(/*native=*/true));
  if (!in.read_image(0, 0, 0, nch, OIIO::TypeDesc::UNKNOWN, native.data()))
    throw_io_error("read", path, in.geterror());
  const size_t pixels = size_t(spec.width) * size_t(spec.height);
  bool ok = true;
  if (spec.channelformats.empty()) {
    ok = OIIO::convert_pixel_values(spec.format, native.data(), type, out, int(pixels * nch));
  } else {  // a format per channel (OpenEXR), packed in the file's order
    const auto native_pixel = OIIO::stride_t(spec.pixel_bytes(/*native=*/true));
    const auto out_pixel = OIIO::stride_t(type.size() * size_t(nch));
    size_t offset = 0;
    for (int c = 0; ok && c < nch; ++c) {
      OIIO::TypeDesc format = spec.channelformats[size_t(c)];
      ok = OIIO::convert_image(1, spec.width, spec.height, 1, native.data() + offset, format,
                               native_pixel, OIIO::AutoStride, OIIO::AutoStride,
                               static_cast<std::byte*>(out) + size_t(c) * type.size(), type,
                               out_pixel, out_pixel * spec.width, OIIO::AutoStride);
      offset += format.size();
    }
  }
  if (!ok) throw_io_error("read", path, fmt::format("no conversion of its pixels to {}", type));
}

}  // namespace

Image read_image(const std::string& path, ImageFileDecoding* decoding) {
  note_input_file(path);
  auto in = open_image_input(path);
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
    throw_io_error("read", path, fmt::format("its header gives {}x{} pixels of {} channels",
                                             spec.width, spec.height, spec.nchannels));
  // A volume (OpenVDB's, read through the .vdb extension) would be read as `depth` images into
  // the space of one. (Not tested: no writer here makes a volume, and OpenImageIO reads TIFF's
  // ImageDepth tag as depth 1.)
  if (spec.depth != 1)
    throw_io_error("read", path, fmt::format("it is a volume of depth {}, not an image", spec.depth));
  // Floats for the image, 16-bit integers while reading integer files, and the file's own values
  // where they are converted: checked before allocating, since a header of a few bytes can
  // claim any size.
  const bool floating = spec.format.is_floating_point();
  const OIIO::TypeDesc type = floating ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT16;
  double pixel_bytes = (floating ? 4.0 : 6.0) * spec.nchannels +
                       (reads_as_is(spec, type) ? 0.0 : double(spec.pixel_bytes(/*native=*/true)));
  double bytes = pixel_bytes * double(spec.width) * double(spec.height);
  std::string tiling;
  if (spec.tile_width > 0 && spec.tile_height > 0) {
    // OpenImageIO reads a tiled file through a buffer of whole tiles: a header may claim tiles
    // of any size (a 519-byte OpenEXR file's 4 x 171180036 tiles zero-filled gigabytes).
    auto whole_tiles = [](int pixels, int tile) { return std::ceil(double(pixels) / tile) * tile; };
    bytes += double(spec.pixel_bytes(/*native=*/true)) * whole_tiles(spec.width, spec.tile_width) *
             whole_tiles(spec.height, spec.tile_height);
    tiling = fmt::format(" in tiles of {}x{}", spec.tile_width, spec.tile_height);
  }
  if (auto shortfall = memory_shortfall(bytes))
    throw_io_error("read", path,
                   fmt::format("its {}x{} pixels of {} channels{} would need {}", spec.width,
                               spec.height, spec.nchannels, tiling, *shortfall));
  std::vector<std::string> names = spec.channelnames;
  names.resize(size_t(spec.nchannels));
  for (int c = 0; c < spec.nchannels; ++c)
    if (names[c].empty()) names[c] = fmt::format("channel{}", c);
  Image image(spec.width, spec.height, names);
  const int nch = spec.nchannels;

  if (floating) {
    read_pixels(*in, path, type, image.data().data());
    return image;
  }
  std::vector<uint16_t> raw(image.data().size());
  read_pixels(*in, path, type, raw.data());
  const bool linear = is_linear_colorspace(spec);
  if (decoding) *decoding = {true, !linear, spec.alpha_channel};
  const auto& table = srgb_decode_table16();
  std::vector<float>& data = image.data();
  for (size_t i = 0; i < raw.size(); ++i) {
    // Alpha is coverage, never display-encoded.
    bool alpha = int(i % nch) == spec.alpha_channel;
    data[i] = linear || alpha ? float(raw[i]) / 65535.0f : table[raw[i]];
  }
  return image;
}

namespace {

bool is_exr(const std::filesystem::path& path) { return lowercase_extension(path) == ".exr"; }

// Writes `image` to `path` through OIIO; returns OIIO's error message, empty on success.
std::string write_with_oiio(const std::string& path, const Image& image, bool exr) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return OIIO::geterror();
  const int w = image.width(), h = image.height();
  bool ok;
  if (exr) {
    OIIO::ImageSpec spec(w, h, image.channel_count(), OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channels();
    spec.attribute("oiio:ColorSpace", "Linear");
    if (const Image::Frame& f = image.frame(); f.full_width > 0) {
      spec.x = f.x;
      spec.y = f.y;
      spec.full_width = f.full_width;
      spec.full_height = f.full_height;
    }
    ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, image.data().data());
  } else {
    // Display formats: the colour channels only (one grey channel for images with fewer
    // than three), display-encoded and quantised.
    const int nch = image.channel_count() >= 3 ? 3 : 1;
    OIIO::ImageSpec spec(w, h, nch, OIIO::TypeDesc::UINT8);
    spec.channelnames = nch == 3 ? std::vector<std::string>{"R", "G", "B"}
                                 : std::vector<std::string>{"Y"};
    spec.attribute("oiio:ColorSpace", "sRGB");
    std::vector<uint8_t> bytes(size_t(w) * h * nch);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < nch; ++c)
          bytes[(size_t(y) * w + x) * nch + c] = to_display_8bit(image.at(x, y, c));
    ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  }
  std::string error = ok ? "" : out->geterror();
  if (!out->close() && error.empty()) error = out->geterror();
  if (!ok && error.empty()) error = "write failed";
  return error;
}

}  // namespace

void write_image(const std::string& path, const Image& image) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path temp = temporary_path(path);  // OIIO picks the format by the extension it keeps
  std::string error = write_with_oiio(temp.string(), image, is_exr(target));
  std::error_code ec;
  if (error.empty()) {
    fs::rename(temp, target, ec);
    if (!ec) return;
    error = ec.message();
  }
  fs::remove(temp, ec);
  throw_io_error("write", path, error);
}

}  // namespace entropic

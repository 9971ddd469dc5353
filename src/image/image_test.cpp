#include "image/image.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <OpenImageIO/imageio.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace entropic {
namespace {

namespace fs = std::filesystem;

// A fresh, empty directory per test, removed afterwards.
class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("entropic_image_test_{}_{}", getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  size_t file_count() const {
    return size_t(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  // read_image()'s message for a file of these bytes named bad.exr ("no error" if it reads).
  std::string read_error(const std::string& bytes) const {
    std::ofstream(path("bad.exr"), std::ios::binary) << bytes;
    return read_error_of(path("bad.exr"));
  }
  // read_image()'s message for a file ("no error" if it reads).
  static std::string read_error_of(const std::string& file) {
    try {
      read_image(file);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

// A little-endian 32-bit field of an OpenEXR header.
std::string le32(uint32_t v) { return {char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; }

TEST(Srgb, KnownPoints) {
  // The two branches of IEC 61966-2-1 meet at linear 0.0031308 = encoded 0.04045.
  EXPECT_NEAR(srgb_encode(0.0031308f), 0.04045f, 1e-6f);
  EXPECT_NEAR(srgb_decode(0.04045f), 0.0031308f, 1e-7f);
  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357...
  EXPECT_NEAR(srgb_encode(0.5f), 0.735357f, 1e-6f);
  EXPECT_NEAR(srgb_encode(0.001f), 0.01292f, 1e-7f);  // linear segment: 12.92 v
  EXPECT_EQ(srgb_encode(0.0f), 0.0f);
  EXPECT_NEAR(srgb_encode(1.0f), 1.0f, 1e-6f);
}

TEST(Srgb, Slope) {
  EXPECT_EQ(srgb_encode_slope(0.001f), 12.92f);  // the linear segment
  EXPECT_EQ(srgb_encode_slope(0.0f), 0.0f);
  // (1.055 / 2.4) * 0.5^(1/2.4 - 1) = 0.439583... * 1.498307... = 0.658631...
  EXPECT_NEAR(srgb_encode_slope(0.5f), 0.658631f, 1e-5f);
  // Against a central difference of srgb_encode.
  const float h = 1e-3f;
  EXPECT_NEAR(srgb_encode_slope(0.2f), (srgb_encode(0.2f + h) - srgb_encode(0.2f - h)) / (2 * h),
              1e-3f);
}

TEST(Srgb, RoundTrip) {
  for (int i = 0; i <= 1000; ++i) {
    float v = i / 1000.0f;
    EXPECT_NEAR(srgb_decode(srgb_encode(v)), v, 2e-6f) << v;
  }
}

TEST(Srgb, EightBitCodesSurviveDecoding) {
  for (int k = 0; k < 256; ++k) EXPECT_EQ(to_display_8bit(srgb_decode(k / 255.0f)), k);
  EXPECT_EQ(to_display_8bit(-1), 0);
  EXPECT_EQ(to_display_8bit(7), 255);
  EXPECT_EQ(to_display_8bit(std::nanf("")), 0);
}

TEST(Image, ChannelsAndColour) {
  Image im(2, 3, {"R", "G", "B", "spp"});
  EXPECT_EQ(im.channel_index("spp"), 3);
  EXPECT_EQ(im.channel_index("A"), -1);
  im.set_rgb(1, 2, RGB(0.25f, 0.5f, 0.75f));
  im.at(1, 2, 3) = 16;
  EXPECT_EQ(im.rgb_at(1, 2), RGB(0.25f, 0.5f, 0.75f));
  EXPECT_EQ(im.data()[(2 * 2 + 1) * 4 + 3], 16);
  EXPECT_EQ(im.rgb_at(0, 0), RGB(0));

  Image grey(1, 1, {"Y"});
  grey.set_rgb(0, 0, RGB(1, 0, 0));  // stored as luminance
  EXPECT_FLOAT_EQ(grey.at(0, 0, 0), 0.2126f);
  EXPECT_EQ(grey.rgb_at(0, 0), RGB(0.2126f));
}

TEST_F(ImageFiles, ExrKeepsEveryChannelAndExactFloats) {
  Image im(3, 2, {"R", "G", "B", "spp", "contrast"});
  const float values[] = {0.0f, 1e-7f, 12345.678f, -3.5f, 0.1f, 65504.5f, 1e30f, 0.333333f};
  for (size_t i = 0; i < im.data().size(); ++i) im.data()[i] = values[i % 8] + float(i);
  write_image(path("a.exr"), im);
  EXPECT_EQ(file_count(), 1u);  // no temporary left behind

  Image back = read_image(path("a.exr"));
  ASSERT_EQ(back.width(), 3);
  ASSERT_EQ(back.height(), 2);
  ASSERT_EQ(back.channel_count(), 5);
  // OIIO may reorder the channels (EXR stores them sorted); compare by name.
  for (int c = 0; c < im.channel_count(); ++c) {
    int bc = back.channel_index(im.channels()[c]);
    ASSERT_GE(bc, 0) << im.channels()[c];
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) EXPECT_EQ(back.at(x, y, bc), im.at(x, y, c));
  }
  EXPECT_EQ(back.channels()[0], "R");
}

TEST_F(ImageFiles, PngRoundTripWithinQuantisation) {
  Image im = Image::rgb(4, 3);
  for (size_t i = 0; i < im.data().size(); ++i) im.data()[i] = float(i) / 40.0f;  // 0 .. 0.875
  im.at(3, 2, 2) = 5.0f;                                                        // clamped
  write_image(path("a.png"), im);
  Image back = read_image(path("a.png"));
  ASSERT_EQ(back.channel_count(), 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(to_display_8bit(back.at(x, y, c)), to_display_8bit(im.at(x, y, c)));
        EXPECT_NEAR(srgb_encode(back.at(x, y, c)), std::min(1.0f, srgb_encode(im.at(x, y, c))),
                    0.5f / 255 + 1e-6f);
      }
  EXPECT_FLOAT_EQ(back.at(3, 2, 2), 1.0f);
}

TEST_F(ImageFiles, GreyPngHasOneChannel) {
  Image im(2, 1, {"Y"});
  im.at(1, 0, 0) = 0.5f;
  write_image(path("g.png"), im);
  Image back = read_image(path("g.png"));
  ASSERT_EQ(back.channel_count(), 1);
  EXPECT_EQ(to_display_8bit(back.at(1, 0, 0)), 188);  // round(0.735357 * 255)
  EXPECT_EQ(back.at(0, 0, 0), 0);
}

TEST_F(ImageFiles, EightBitFileMarkedLinearIsNotDecoded) {
  OIIO::ImageSpec spec(1, 1, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "Linear");
  const unsigned char pixel[3] = {51, 102, 255};
  auto out = OIIO::ImageOutput::create(path("lin.png"));
  ASSERT_TRUE(out && out->open(path("lin.png"), spec) &&
              out->write_image(OIIO::TypeDesc::UINT8, pixel) && out->close());
  Image back = read_image(path("lin.png"));
  EXPECT_FLOAT_EQ(back.at(0, 0, 0), 0.2f);
  EXPECT_FLOAT_EQ(back.at(0, 0, 1), 0.4f);
  EXPECT_FLOAT_EQ(back.at(0, 0, 2), 1.0f);
}

// A file whose channels have different formats (OpenEXR: half and float) converts channel by
// channel: every value exact.
TEST_F(ImageFiles, ExrWithAFormatPerChannelReadsEveryValue) {
  OIIO::ImageSpec spec(3, 2, 2, OIIO::TypeDesc::FLOAT);
  spec.channelformats = {OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT};
  spec.channelnames = {"R", "Z"};
  // Interleaved floats; the R values are halves exactly.
  const float pixels[12] = {0.5f, 1e-7f, 2.0f, 3.25f, -1.5f, 1e9f, 0.0f, 7.0f, 0.125f, -2e-5f,
                            1024.0f, 0.3f};
  auto out = OIIO::ImageOutput::create(path("mixed.exr"));
  ASSERT_TRUE(out && out->open(path("mixed.exr"), spec) &&
              out->write_image(OIIO::TypeDesc::FLOAT, pixels) && out->close());
  Image back = read_image(path("mixed.exr"));
  ASSERT_EQ(back.channel_count(), 2);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(back.at(i % 3, i / 3, 0), pixels[2 * i]) << i;
    EXPECT_EQ(back.at(i % 3, i / 3, 1), pixels[2 * i + 1]) << i;
  }
}

// A name the file system cannot take is the reader's error about that file (std::filesystem's
// throwing checks reported "filesystem error: status: File name too long" instead).
TEST_F(ImageFiles, NameTooLongIsAReadError) {
  const std::string name = path(std::string(300, 'n') + ".png");
  try {
    read_image(name);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot read image '" + name + "': ", 0), 0u) << e.what();
  }
}

TEST_F(ImageFiles, FailedWriteThrowsAndLeavesNoFile) {
  Image im = Image::rgb(2, 2);
  std::string missing_dir = path("no/such/dir/out.exr");
  try {
    write_image(missing_dir, im);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write image '" + missing_dir + "': "),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(write_image(path("out.notaformat"), im), std::runtime_error);
  EXPECT_EQ(file_count(), 0u);
}

// The free-space check before a render: the estimate is the uncompressed size, and a folder
// whose file system cannot hold it (no disk has 2^60 bytes free) is an error naming both sizes.
TEST_F(ImageFiles, AnImageLargerThanTheFreeSpaceIsAnErrorBeforeWriting) {
  EXPECT_EQ(estimated_image_bytes("a.exr", 100, 50, 3), 60000.0);  // 32-bit floats
  EXPECT_EQ(estimated_image_bytes("a.EXR", 100, 50, 4), 80000.0);
  EXPECT_EQ(estimated_image_bytes("a.png", 100, 50, 3), 15000.0);  // 8 bits
  EXPECT_NO_THROW(check_free_space({{path("small.exr"), 60000}}));
  try {
    check_free_space({{path("huge.exr"), std::ldexp(1.0, 60)}});
    FAIL();
  } catch (const std::runtime_error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("cannot write image '" + path("huge.exr") +
                     "': it needs about 1073741824.0 GiB and the folder '"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find(" free"), std::string::npos) << m;
  }
  EXPECT_EQ(file_count(), 0u);
}

// Images on one file system are checked together: two that each fit in 60% of the free space
// do not fit both (the second is the error, naming the first).
TEST_F(ImageFiles, ImagesOnOneFileSystemShareItsFreeSpace) {
  struct statvfs fs;
  ASSERT_EQ(statvfs(path("").c_str(), &fs), 0);
  const double each = 0.6 * double(fs.f_bavail) * double(fs.f_frsize);
  EXPECT_NO_THROW(check_free_space({{path("a.exr"), each}}));
  try {
    check_free_space({{path("a.exr"), each}, {path("b.png"), each}});
    FAIL();
  } catch (const std::runtime_error& e) {
    std::string m = e.what();
    EXPECT_EQ(m.rfind("cannot write image '" + path("b.png") + "': with '" + path("a.exr") +
                          "' on the same file system it needs about ",
                      0),
              0u)
        << m;
  }
}

TEST_F(ImageFiles, UnreadableFileThrows) {
  try {
    read_image(path("missing.exr"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot read image '" + path("missing.exr") + "': ", 0),
              0u)
        << e.what();
  }
}

// A 4.5-kilobyte OpenEXR file whose fifth attribute claims 1.88 GB (a fuzzing reproducer,
// shortened): an error naming the attribute, before OpenEXR allocates the claimed size.
TEST_F(ImageFiles, ExrAttributeLargerThanTheFileIsAnError) {
  Image im = Image::rgb(4, 4);
  write_image(path("valid.exr"), im);
  EXPECT_NO_THROW(read_image(path("valid.exr")));  // every attribute of a real file fits
  std::string file = le32(20000630) + le32(2) + "compression" + '\0' + "compression" + '\0' +
                     le32(1) + '\0' + "huge" + '\0' + "opaque" + '\0' + le32(1879048192) +
                     std::string(100, 'x');
  std::ofstream(path("huge-attribute.exr"), std::ios::binary) << file;
  try {
    read_image(path("huge-attribute.exr"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot read image '" + path("huge-attribute.exr") +
                  "': its OpenEXR attribute 'huge' claims 1879048192 bytes, but only 100 "
                  "follow in the file");
  }
}

// Standard attributes are checked as OpenEXR's C++ library does (a displayWindow of another
// type crashed OpenImageIO's reader over the core library), and windows must not be empty.
TEST_F(ImageFiles, ExrStandardAttributesOfTheWrongTypeOrEmptyAreErrors) {
  // Version 2, single-part; 0x202 marks the part tiled.
  auto header_with = [&](const std::string& attribute, uint32_t version = 2) {
    return le32(20000630) + le32(version) + attribute + std::string(64, '\0');
  };
  std::string prefix = "cannot read image '" + path("bad.exr") + "': its OpenEXR attribute ";
  EXPECT_EQ(read_error(header_with(std::string("displayWindow\0box@2i\0", 21) + le32(16) +
                                std::string(16, '\0'))),
            prefix + "'displayWindow' is not a box2i of 16 bytes");
  EXPECT_EQ(read_error(header_with(std::string("dataWindow\0box2i\0", 17) + le32(16) + le32(0) +
                                le32(0) + le32(uint32_t(-1)) + le32(3))),
            prefix + "'dataWindow' gives a window of 0 x 4 pixels");
  const std::string tiles = std::string("tiles\0tiledesc\0", 15) + le32(9);
  EXPECT_EQ(read_error(header_with(tiles + le32(0) + le32(4) + '\0', 0x202)),
            prefix + "'tiles' gives tiles of 0 x 4 pixels");
  // Tiles in a scanline file (a fuzzing reproducer: OpenImageIO's reader over the core library
  // divided by zero, SIGFPE, in a Release build too).
  EXPECT_EQ(read_error(header_with(tiles + le32(4) + le32(4) + '\0')),
            prefix + "'tiles' describes tiles, but the file's version field says it has scanlines");
  // A million scanlines without compression are a million chunks: 8 MB of offsets in 64 bytes.
  const std::string channels = std::string("channels\0chlist\0", 16) + le32(19) + "R" + '\0' +
                               le32(1) + std::string(4, '\0') + le32(1) + le32(1) + '\0';
  const std::string uncompressed = std::string("compression\0compression\0", 24) + le32(1) + '\0';
  std::string tall = channels + uncompressed + std::string("dataWindow\0box2i\0", 17) +
                     le32(16) + le32(0) + le32(0) + le32(0) + le32(999999);
  EXPECT_EQ(read_error(header_with(tall)),
            "cannot read image '" + path("bad.exr") +
                "': its OpenEXR header implies 1000000 chunks, whose offsets alone need 8000000 "
                "bytes, but only 63 follow the header");
  // Tiles of one pixel over the largest window: (2^31 - 1)^2 chunks, whose offsets' bytes do not
  // fit in 64 bits (a fuzzing reproducer: a signed overflow, UndefinedBehaviorSanitizer).
  const std::string widest = std::string("dataWindow\0box2i\0", 17) + le32(16) + le32(0) +
                             le32(0) + le32(INT32_MAX - 1) + le32(INT32_MAX - 1);
  EXPECT_EQ(read_error(header_with(channels + uncompressed + widest + tiles + le32(1) + le32(1) +
                                       '\0',
                                   0x202)),
            "cannot read image '" + path("bad.exr") +
                "': its OpenEXR header implies 4611686014132420609 chunks, whose offsets alone "
                "need more than 2^63 bytes, but only 63 follow the header");
  // A type name of 300 characters (a fuzzing reproducer: OpenEXR's core library reported it,
  // read on from inside it and allocated the 1.7 GB that the bytes it then took for a size said).
  EXPECT_EQ(read_error(header_with("huge" + std::string(1, '\0') + std::string(300, 'x') + '\0' +
                                   le32(1) + '\0')),
            "cannot read image '" + path("bad.exr") +
                "': its OpenEXR header has a name or type longer than 255 characters");
  // A header without a compression (a fuzzing reproducer: OpenEXR's core library then chunks
  // by no scanlines, and OpenImageIO's reader over it divided by zero, SIGFPE).
  EXPECT_EQ(read_error(header_with(channels + std::string("dataWindow\0box2i\0", 17) + le32(16) +
                                   std::string(16, '\0'))),
            "cannot read image '" + path("bad.exr") +
                "': its OpenEXR header has no 'compression' attribute, which OpenEXR requires");
}

// Channel lists are checked entry by entry (a mutated list made OpenEXR's core library
// allocate 200 MB for a 414-byte file): names, pixel types, sampling, and the list's end.
TEST_F(ImageFiles, ExrChannelListsThatOpenExrRejectsAreErrors) {
  auto channel = [&](const std::string& name, uint32_t type, uint32_t xs, uint32_t ys) {
    return name + '\0' + le32(type) + std::string(4, '\0') + le32(xs) + le32(ys);
  };
  auto message = [&](const std::string& list) {
    return read_error(le32(20000630) + le32(2) + "anyname" + '\0' + "chlist" + '\0' +
                      le32(uint32_t(list.size())) + list + std::string(64, '\0'));
  };
  std::string prefix =
      "cannot read image '" + path("bad.exr") + "': its OpenEXR attribute 'anyname' is a channel list that ";
  EXPECT_EQ(message(channel("R", 1, 1, 1) + channel("G", 3, 1, 1) + '\0'),
            prefix + "gives channel 2 the pixel type 3");
  EXPECT_EQ(message(channel("R", 2, 0, 1) + '\0'), prefix + "gives channel 1 a sampling of 0 x 1");
  EXPECT_EQ(message(channel("R", 1, 1, 1)), prefix + "has no end");
  EXPECT_EQ(message(channel("R", 1, 1, 1) + '\0' + 'x'), prefix + "has bytes after its end");
  EXPECT_EQ(message(channel("R", 1, 1, 1).substr(0, 10)), prefix + "ends inside channel 1");
  EXPECT_EQ(message(std::string(256, 'n') + '\0' + '\0'),
            prefix + "has a channel name of 256 characters");
}

// The extension names the reader, and only that reader is tried: a valid PNG named .exr is
// an OpenEXR error, not read as the PNG it is.
TEST_F(ImageFiles, OnlyTheReaderTheExtensionNamesIsTried) {
  Image im = Image::rgb(2, 2);
  write_image(path("image.png"), im);
  std::filesystem::copy_file(path("image.png"), path("image.exr"));
  EXPECT_NO_THROW(read_image(path("image.png")));
  try {
    read_image(path("image.exr"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("OpenEXR"), std::string::npos) << e.what();
  }
}

// A 65-byte PNG whose header claims 100000 x 100000 RGB pixels (a fuzzing reproducer): an
// error that names the size, before 60 GB are allocated.
std::string png_claiming(uint32_t width, uint32_t height) {
  auto be32 = [](uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  // The chunk CRC covers the type and the data (PNG spec, section 5.3).
  auto chunk = [&](const std::string& type, const std::string& data) {
    uint32_t crc = 0xffffffffu;
    for (unsigned char c : type + data) {
      crc ^= c;
      for (int k = 0; k < 8; ++k) crc = crc & 1 ? 0xedb88320u ^ (crc >> 1) : crc >> 1;
    }
    return be32(uint32_t(data.size())) + type + data + be32(~crc);
  };
  std::string ihdr = be32(width) + be32(height) + std::string{8, 2, 0, 0, 0};  // 8-bit RGB
  // libpng reads the header up to the first IDAT; its (empty zlib) data is never reached.
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
         chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) + chunk("IEND", "");
}

// OpenImageIO reads a tiled file through whole tiles, so tiles far larger than the image count
// in the memory check (a fuzzing reproducer: 4 x 171180036 tiles on a 5x3 image zero-filled
// gigabytes for over a second).
TEST_F(ImageFiles, TilesLargerThanMemoryAreAnError) {
  OIIO::ImageSpec spec(5, 3, 3, OIIO::TypeDesc::FLOAT);
  spec.tile_width = spec.tile_height = 4;
  const std::vector<float> pixels(45, 0.5f);
  auto out = OIIO::ImageOutput::create(path("tiled.exr"));
  ASSERT_TRUE(out && out->open(path("tiled.exr"), spec) &&
              out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close());
  EXPECT_EQ(read_image(path("tiled.exr")).at(4, 2, 1), 0.5f);
  std::ifstream in(path("tiled.exr"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string tiles = std::string("tiles\0tiledesc\0", 15) + le32(9) + le32(4) + le32(4);
  const size_t at = bytes.find(tiles);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at + tiles.size() - 4, 4, le32(171180036));
  std::ofstream(path("huge-tiles.exr"), std::ios::binary) << bytes;
  // 8 x 171180036 pixels of whole tiles x 12 bytes = 1.64e10 bytes = 15.3 GiB, and the image's
  // own 180 bytes: more than a 1 GiB limit (and less than some machines have).
  ASSERT_EQ(setenv("ENTROPIC_MEMORY_LIMIT_MB", "1024", 1), 0);
  EXPECT_EQ(read_error_of(path("huge-tiles.exr")),
            "cannot read image '" + path("huge-tiles.exr") +
                "': its 5x3 pixels of 3 channels in tiles of 4x171180036 would need about 15.3 "
                "GiB, more than the 1.0 GiB ENTROPIC_MEMORY_LIMIT_MB allows");
  unsetenv("ENTROPIC_MEMORY_LIMIT_MB");
}

TEST_F(ImageFiles, AHeaderClaimingMoreThanMemoryIsAnError) {
  std::string file = path("huge.png");
  std::ofstream(file, std::ios::binary) << png_claiming(100000, 100000);
  try {
    read_image(file);
    FAIL();
  } catch (const std::runtime_error& e) {
    // 10^10 pixels x 3 channels x 7 bytes (a float, a 16-bit integer while reading and the
    // file's 8 bits) = 2.1e11 bytes = 195.6 GiB.
    EXPECT_EQ(std::string(e.what()).rfind("cannot read image '" + file + "': its 100000x100000 "
                                          "pixels of 3 channels would need about 195.6 GiB, more "
                                          "than this machine's ", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace entropic

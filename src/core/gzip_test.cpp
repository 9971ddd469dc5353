// gzip input: bytes made by `gzip -n -9` (GNU gzip, not zlib's writer) decompress to what
// was compressed; concatenated members join; damaged data is refused with its reason.
#include "core/gzip.h"

#include <gtest/gtest.h>

#include "core/file_path.h"

namespace entropic {
namespace {

// printf 'hello\n' | gzip -n -9, and the same for 'world\n'.
const unsigned char kHello[] = {0x1f, 0x8b, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02,
                                0x03, 0xcb, 0x48, 0xcd, 0xc9, 0xc9, 0xe7, 0x02, 0x00,
                                0x20, 0x30, 0x3a, 0x36, 0x06, 0x00, 0x00, 0x00};
const unsigned char kWorld[] = {0x1f, 0x8b, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02,
                                0x03, 0x2b, 0xcf, 0x2f, 0xca, 0x49, 0xe1, 0x02, 0x00,
                                0xa8, 0x61, 0x38, 0xdd, 0x06, 0x00, 0x00, 0x00};

std::string bytes(const unsigned char* data, size_t n) { return std::string(reinterpret_cast<const char*>(data), n); }

std::string reason(const std::string& compressed) {
  try {
    gunzip(compressed);
  } catch (const FileReadError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Gzip, DecompressesWhatGzipWrote) {
  EXPECT_EQ(gunzip(bytes(kHello, sizeof kHello)), "hello\n");
  EXPECT_EQ(gunzip(bytes(kHello, sizeof kHello) + bytes(kWorld, sizeof kWorld)), "hello\nworld\n");
}

TEST(Gzip, NamesEndingInGz) {
  EXPECT_TRUE(is_gzip_name("scene.pbrt.gz"));
  EXPECT_FALSE(is_gzip_name("scene.pbrt"));
  EXPECT_FALSE(is_gzip_name("gz"));
}

TEST(Gzip, DamagedDataIsRefusedWithItsReason) {
  std::string hello = bytes(kHello, sizeof kHello);
  EXPECT_EQ(reason("ply\n"), "it is named .gz but is not gzip data");
  EXPECT_EQ(reason(""), "it is named .gz but is not gzip data");
  EXPECT_EQ(reason(hello.substr(0, 14)), "its gzip data is truncated");
  std::string bad_crc = hello;
  bad_crc[19] ^= 0x40;  // the CRC-32 of the trailer
  EXPECT_EQ(reason(bad_crc), "its gzip data is corrupt (incorrect data check)");
  std::string bad_method = hello;
  bad_method[2] = 0x07;  // only deflate (8) exists
  EXPECT_EQ(reason(bad_method), "its gzip data is corrupt (unknown compression method)");
}

}  // namespace
}  // namespace entropic

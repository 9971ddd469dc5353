#include "core/gzip.h"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <climits>

#include "core/file_path.h"
#include "core/memory.h"

namespace entropic {

bool is_gzip_name(std::string_view path) { return path.ends_with(".gz"); }

namespace {

// Owns the zlib stream so that every exit path frees it.
class Inflater {
 public:
  Inflater() {
    // 16 + MAX_WBITS: gzip framing only (a .gz file is not a bare zlib stream).
    if (inflateInit2(&stream_, 16 + MAX_WBITS) != Z_OK) throw FileReadError("zlib cannot start");
  }
  ~Inflater() { inflateEnd(&stream_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
  z_stream& stream() { return stream_; }

 private:
  z_stream stream_{};
};

// The size the output may grow to next: doubling, but refused before it outgrows memory, so
// that a small file that claims gigabytes (a "gzip bomb") gets an error, not an OOM kill.
size_t grown_capacity(size_t size) {
  size_t next = std::max<size_t>(size * 2, 1 << 16);
  if (auto shortfall = memory_shortfall(double(next)))
    throw FileReadError(fmt::format("its decompressed contents need {}", *shortfall));
  return next;
}

}  // namespace

std::string gunzip(std::string_view compressed) {
  if (compressed.size() < 2 || (unsigned char)compressed[0] != 0x1f ||
      (unsigned char)compressed[1] != 0x8b)
    throw FileReadError("it is named .gz but is not gzip data");
  Inflater inflater;
  z_stream& z = inflater.stream();
  // zlib counts in 32-bit units: feed the input in pieces of at most UINT_MAX bytes.
  const unsigned char* in = reinterpret_cast<const unsigned char*>(compressed.data());
  size_t in_left = compressed.size();
  std::string out(grown_capacity(compressed.size() * 2), '\0');
  size_t produced = 0;
  while (true) {
    if (z.avail_in == 0 && in_left > 0) {
      z.next_in = const_cast<unsigned char*>(in);
      z.avail_in = unsigned(std::min<size_t>(in_left, UINT_MAX));
      in += z.avail_in, in_left -= z.avail_in;
    }
    if (produced == out.size()) out.resize(grown_capacity(out.size()));
    size_t room = std::min<size_t>(out.size() - produced, UINT_MAX);
    z.next_out = reinterpret_cast<unsigned char*>(out.data() + produced);
    z.avail_out = unsigned(room);
    int status = inflate(&z, Z_NO_FLUSH);
    produced += room - z.avail_out;
    if (status == Z_STREAM_END) {
      // gzip allows several members one after the other (`cat a.gz b.gz`).
      if (z.avail_in == 0 && in_left == 0) break;
      if (inflateReset(&z) != Z_OK) throw FileReadError("zlib cannot restart");
      continue;
    }
    if (status == Z_BUF_ERROR && z.avail_in == 0 && in_left == 0)
      throw FileReadError("its gzip data is truncated");
    if (status != Z_OK && status != Z_BUF_ERROR)
      throw FileReadError(fmt::format("its gzip data is corrupt ({})", z.msg ? z.msg : "zlib error"));
  }
  out.resize(produced);
  return out;
}

}  // namespace entropic

// Deterministic randomness: integer hashing (so that every sample is a pure function of its
// coordinates) and the PCG32 generator (O'Neill 2014) for sequential streams.
#pragma once

#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "core/math.h"

namespace entropic {

// 64-bit finaliser with good avalanche (Stafford's "Mix13" variant of MurmurHash3's fmix64).
inline uint64_t mix_bits(uint64_t v) {
  v ^= v >> 31;
  v *= 0x7fb5d329728ea185ULL;
  v ^= v >> 27;
  v *= 0x81dadef4bc2dd44dULL;
  v ^= v >> 33;
  return v;
}

// Hashes any number of integers into one 64-bit value.
inline uint64_t hash_values(std::initializer_list<uint64_t> values) {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (uint64_t v : values) h = mix_bits(h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)));
  return h;
}

inline float hash_float(uint64_t h) { return std::min(float(h >> 40) * 0x1p-24f, kOneMinusEpsilon); }

// A uniform value in [0, 1) that is a pure function of two vectors' bits (a point and a
// direction: per-hit or per-ray choices that must not use sampler dimensions).
inline float hash_float(const Vec3& a, const Vec3& b) {
  auto bits = [](float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return uint64_t(u);
  };
  return hash_float(
      hash_values({bits(a.x), bits(a.y), bits(a.z), bits(b.x), bits(b.y), bits(b.z)}));
}

class PCG32 {
 public:
  PCG32() = default;
  PCG32(uint64_t sequence, uint64_t seed) { set_sequence(sequence, seed); }
  void set_sequence(uint64_t sequence, uint64_t seed) {
    state_ = 0;
    inc_ = (sequence << 1) | 1;
    next_u32();
    state_ += seed;
    next_u32();
  }
  uint32_t next_u32() {
    uint64_t old = state_;
    state_ = old * 0x5851f42d4c957f2dULL + inc_;
    uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
  }
  float uniform() { return std::min(float(next_u32()) * 0x1p-32f, kOneMinusEpsilon); }
  // Skips `delta` outputs in O(log delta) (Brown 1994, as in the PCG reference code).
  void advance(int64_t delta) {
    uint64_t mult = 0x5851f42d4c957f2dULL, plus = inc_, acc_mult = 1, acc_plus = 0;
    uint64_t d = uint64_t(delta);
    while (d > 0) {
      if (d & 1) {
        acc_mult *= mult;
        acc_plus = acc_plus * mult + plus;
      }
      plus = (mult + 1) * plus;
      mult *= mult;
      d /= 2;
    }
    state_ = acc_mult * state_ + acc_plus;
  }

 private:
  uint64_t state_ = 0x853c49e6748fea9bULL, inc_ = 0xda3e39cb94b95bdbULL;
};

}  // namespace entropic

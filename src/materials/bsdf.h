// Scattering functions. A BxDF works in the local shading frame (normal = +z); a BSDF wraps one
// with the frame of a hit point and answers in world space.
#pragma once

#include <optional>

#include "core/math.h"
#include "core/rgb.h"

namespace entropic {

// Radiance or importance transport; refraction scales radiance by 1/eta^2 only for Radiance.
enum class TransportMode { Radiance, Importance };

enum BxDFFlags : unsigned {
  kReflection = 1,
  kTransmission = 2,
  kDiffuse = 4,
  kGlossy = 8,
  kSpecular = 16,
};

struct BSDFSample {
  RGB f;                 // BSDF value (not multiplied by the cosine)
  Vec3 wi;               // sampled incident direction
  float pdf = 0;         // solid-angle density; for specular lobes the discrete probability
  unsigned flags = 0;    // the lobe that was sampled
  float eta = 1;         // relative index of refraction for transmission, 1 otherwise
  bool pdf_is_proportional = false;  // true for stochastic (layered) BxDFs
  bool is_specular() const { return flags & kSpecular; }
  bool is_transmission() const { return flags & kTransmission; }
};

class BxDF {
 public:
  virtual unsigned flags() const = 0;
  virtual RGB f(const Vec3& wo, const Vec3& wi, TransportMode mode) const = 0;
  // Samples wi given wo; `uc` picks among lobes, `u` samples within one.
  virtual std::optional<BSDFSample> sample_f(const Vec3& wo, float uc, Point2 u,
                                             TransportMode mode) const = 0;
  virtual float pdf(const Vec3& wo, const Vec3& wi, TransportMode mode) const = 0;
  // Removes roughness-dependent noise on rough paths (pbrt's "regularize"); default: nothing.
  virtual void regularize() {}

 protected:
  ~BxDF() = default;  // allocated in a ScratchBuffer, never deleted through the base
};

class BSDF {
 public:
  BSDF() = default;
  BSDF(const Normal3& ns, const Vec3& dpdu, BxDF* bxdf)
      : frame_(Frame::from_xz(dpdu, ns)), bxdf_(bxdf), flags_(bxdf->flags()) {}
  explicit operator bool() const { return bxdf_ != nullptr; }
  // Kept from construction: every evaluation and sample asks, several times per bounce.
  unsigned flags() const { return flags_; }
  bool is_specular_only() const {
    return (flags_ & kSpecular) && !(flags_ & (kDiffuse | kGlossy));
  }
  // pbrt-v4's path regularisation: near-specular lobes become rougher (BxDF::regularize).
  void regularize() {
    bxdf_->regularize();
    flags_ = bxdf_->flags();
  }
  Normal3 shading_normal() const { return frame_.z; }
  Vec3 to_local(const Vec3& v) const { return frame_.to_local(v); }
  Vec3 from_local(const Vec3& v) const { return frame_.from_local(v); }

  RGB f(const Vec3& wo_world, const Vec3& wi_world,
        TransportMode mode = TransportMode::Radiance) const;
  std::optional<BSDFSample> sample_f(const Vec3& wo_world, float uc, Point2 u,
                                     TransportMode mode = TransportMode::Radiance) const;
  float pdf(const Vec3& wo_world, const Vec3& wi_world,
            TransportMode mode = TransportMode::Radiance) const;

 private:
  Frame frame_;
  BxDF* bxdf_ = nullptr;  // in the caller's ScratchBuffer
  unsigned flags_ = 0;
};

}  // namespace entropic

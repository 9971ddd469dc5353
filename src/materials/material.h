// Materials turn a surface hit into a BSDF. Material plugins read textures from the named
// texture table and may refer to other named materials (mix).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/interaction.h"
#include "core/registry.h"
#include "core/scratch.h"
#include "materials/bsdf.h"
#include "textures/texture.h"

namespace entropic {

class Medium;

class Material {
 public:
  virtual ~Material() = default;
  // The BSDF at `si`; an empty BSDF for "interface" (the ray passes through unchanged).
  // `u` is a per-hit uniform value for stochastic choices (mix material).
  virtual BSDF bsdf(const SurfaceInteraction& si, float u, ScratchBuffer& scratch) const = 0;
  // Whether bsdf() reads `u`: callers need not make one (a hash per hit) for other materials.
  bool uses_choice() const { return uses_choice_; }
  // False for a material whose bsdf() is always empty ("interface"): its surfaces only bound
  // media, so every ray goes through them, shadow rays included, as the shadow rays of
  // pbrt-v4's volpath skip surfaces without a material.
  virtual bool has_bsdf() const { return true; }
  // The medium the material fills its shape with, or null: "subsurface" is rendered as its
  // dielectric boundary around a homogeneous interior (media/subsurface_material.cpp).
  virtual std::shared_ptr<const Medium> interior() const { return nullptr; }

 protected:
  explicit Material(bool uses_choice = false) : uses_choice_(uses_choice) {}

 private:
  bool uses_choice_;
};

struct MaterialContext {
  const NamedTextures* textures = nullptr;
  std::string search_directory;  // where relative file names (normal maps) resolve
  // Looks up a named material for materials that combine others ("mix"); throws a SceneError
  // at `loc` if it does not exist.
  std::function<std::shared_ptr<const Material>(const std::string& name, const FileLoc& loc)>
      named_material;
};

using MaterialRegistry = Registry<std::shared_ptr<const Material>, MaterialContext>;
MaterialRegistry& material_registry();

}  // namespace entropic

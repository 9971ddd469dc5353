// The parameters pbrt-v4's layered materials (coateddiffuse, coatedconductor) share: the
// coating's thickness and the medium inside it, and the random walks' depth and count.
#pragma once

#include <memory>
#include <vector>

#include "core/param_dict.h"
#include "materials/layered_bxdf.h"
#include "textures/texture.h"

namespace entropic {

class LayerParams {
 public:
  static std::vector<ParamSpec> param_specs();
  LayerParams(const ParamDict& params, const NamedTextures& textures);
  LayerSettings settings(const TextureEvalContext& ctx) const;

 private:
  std::shared_ptr<const Texture> thickness_, g_, albedo_;
  int max_depth_, samples_;
};

}  // namespace entropic

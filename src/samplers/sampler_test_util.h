// Helpers shared by the sampler tests: sampler creation through the registry.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/test_params.h"
#include "samplers/sampler.h"

namespace entropic::testing {

inline std::shared_ptr<Sampler> make_sampler(const std::string& name, std::vector<Parameter> params,
                                             Point2i resolution = {16, 16}) {
  return sampler_registry().create(name, ParamDict(std::move(params), test_loc(1)),
                                   SamplerContext{resolution}, test_loc(1));
}

// The message of the SceneError that creating the sampler throws ("" if none).
inline std::string creation_error(const std::string& name, std::vector<Parameter> params) {
  try {
    make_sampler(name, std::move(params));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace entropic::testing

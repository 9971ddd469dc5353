// Helpers shared by the sampler tests: parameter lists and sampler creation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "samplers/sampler.h"

namespace entropic::testing {

inline FileLoc test_loc(int line) {
  return FileLoc{source_file("s.pbrt"), line, 5};
}

inline Parameter int_param(const std::string& name, int v, int line = 1) {
  Parameter p{ParamType::Integer, name, {double(v)}, {}, {}, test_loc(line)};
  return p;
}

inline Parameter string_param(const std::string& name, const std::string& v, int line = 1) {
  Parameter p{ParamType::String, name, {}, {v}, {}, test_loc(line)};
  return p;
}

inline Parameter bool_param(const std::string& name, bool v, int line = 1) {
  Parameter p{ParamType::Bool, name, {}, {}, {v}, test_loc(line)};
  return p;
}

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

// Oracles for the radiosity tests: created through their registry, evaluated on given samples.
// Test support only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/test_params.h"
#include "radiosity/oracle.h"

namespace entropic::test {

// Every oracle the radiosity module registers.
inline constexpr const char* kOracleNames[] = {"tp", "ti", "ks", "is", "rs",
                                               "mi", "kl", "cs", "hl", "vt"};

inline std::shared_ptr<const Oracle> make_oracle(const std::string& name,
                                                 std::vector<Parameter> params = {}) {
  return oracle_registry().create(name, ParamDict(std::move(params), test_loc(1)),
                                  OracleContext{}, test_loc(1));
}

// The message of the SceneError that creating the oracle throws ("" if none).
inline std::string creation_error(const std::string& name, std::vector<Parameter> params) {
  try {
    make_oracle(name, std::move(params));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// The areas of the hand-computed kernels: A_i = 2, A_j = 0.5, A_T = 10.
struct Areas {
  double receiver = 2, source = 0.5, total = 10;
};

inline double kernel(const Oracle& oracle, const std::vector<float>& F, Areas areas = {},
                     const std::vector<float>& point_factors = {}) {
  return oracle.kernel(OracleInput{areas.receiver, areas.source, areas.total, F, point_factors});
}
inline double kernel(const std::string& name, const std::vector<float>& F, Areas areas = {},
                     std::vector<Parameter> params = {}) {
  return kernel(*make_oracle(name, std::move(params)), F, areas);
}

}  // namespace entropic::test

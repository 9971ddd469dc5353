// Parameters as the parser produces them, for tests that create plugins through their
// registries and check the locations in error messages. Test support only.
#pragma once

#include <string>
#include <vector>

#include "core/param_dict.h"

namespace entropic {

inline FileLoc test_file_loc(const std::string& file, int line, int column) {
  return FileLoc{source_file(file), line, column};
}

inline Parameter make_number_param(ParamType type, const std::string& name,
                                   std::vector<double> values, FileLoc loc) {
  return Parameter{type, name, std::move(values), {}, {}, std::move(loc)};
}

inline Parameter make_string_param(ParamType type, const std::string& name,
                                   std::vector<std::string> values, FileLoc loc) {
  return Parameter{type, name, {}, std::move(values), {}, std::move(loc)};
}

inline Parameter make_bool_param(const std::string& name, bool value, FileLoc loc) {
  return Parameter{ParamType::Bool, name, {}, {}, {value}, std::move(loc)};
}

}  // namespace entropic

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

// Where the tests' parameters stand unless a test needs its own: line `line`, column 5 of
// "s.pbrt", so that expected messages read "s.pbrt:<line>:5: error: ...".
inline FileLoc test_loc(int line) { return test_file_loc("s.pbrt", line, 5); }

// Parameters at test_loc(line).
inline Parameter number_param(ParamType type, const std::string& name, std::vector<double> values,
                              int line = 1) {
  return make_number_param(type, name, std::move(values), test_loc(line));
}
inline Parameter float_param(const std::string& name, float value, int line = 1) {
  return number_param(ParamType::Float, name, {double(value)}, line);
}
inline Parameter int_param(const std::string& name, int value, int line = 1) {
  return number_param(ParamType::Integer, name, {double(value)}, line);
}
inline Parameter string_param(ParamType type, const std::string& name,
                              std::vector<std::string> values, int line = 1) {
  return make_string_param(type, name, std::move(values), test_loc(line));
}
inline Parameter string_param(const std::string& name, const std::string& value, int line = 1) {
  return string_param(ParamType::String, name, {value}, line);
}
inline Parameter bool_param(const std::string& name, bool value, int line = 1) {
  return Parameter{ParamType::Bool, name, {}, {}, {value}, test_loc(line)};
}

}  // namespace entropic

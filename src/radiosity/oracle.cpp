#include "radiosity/oracle.h"

#include <fmt/format.h>

namespace entropic {

OracleRegistry& oracle_registry() {
  static OracleRegistry registry("oracle");
  return registry;
}

ParamSpec lines_param(int default_lines) {
  return {"lines", "integer", std::to_string(default_lines),
          "random lines (point pairs) per link for the form-factor samples"};
}

int read_lines(const ParamDict& params, int default_lines) {
  int lines = params.get_int("lines", default_lines);
  if (lines < 1) throw_error(params.find("lines")->loc, "'lines' must be at least 1");
  return lines;
}

double mean_of(std::span<const float> F) {
  if (F.empty()) return 0;
  double sum = 0;
  for (float f : F) sum += f;
  return sum / double(F.size());
}

}  // namespace entropic

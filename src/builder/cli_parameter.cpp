#include "builder/cli_parameter.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <sstream>

namespace entropic {

namespace {

// A number, or "inf" (as scene files allow, e.g. "float threshold" inf); never NaN.
std::optional<double> parse_number(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || std::isnan(v)) return std::nullopt;
  return v;
}

size_t tuple_size(ParamType t) {
  switch (t) {
    case ParamType::Point2:
    case ParamType::Vector2:
      return 2;
    case ParamType::Point3:
    case ParamType::Vector3:
    case ParamType::Normal3:
    case ParamType::RGB:
      return 3;
    default:
      return 1;
  }
}

}  // namespace

Parameter parse_cli_parameter(const std::string& declaration, const std::vector<std::string>& values) {
  FileLoc cli;
  std::istringstream words(declaration);
  std::string type_word, name, extra;
  words >> type_word >> name;
  if (name.empty() || (words >> extra))
    throw_error(cli, "--param \"{}\": the declaration must be \"type name\"", declaration);
  std::optional<ParamType> type = parse_param_type(type_word);
  if (!type) throw_error(cli, "--param \"{}\": unknown parameter type '{}'", declaration, type_word);
  if (values.empty()) throw_error(cli, "--param \"{}\" needs at least one value", declaration);

  Parameter p{*type, name, {}, {}, {}, cli};
  for (const std::string& v : values) {
    switch (p.type) {
      case ParamType::String:
      case ParamType::Texture:
        p.strings.push_back(v);
        break;
      case ParamType::Bool:
        if (v != "true" && v != "false")
          throw_error(cli, "--param \"{}\": '{}' is not true or false", declaration, v);
        p.bools.push_back(v == "true");
        break;
      case ParamType::Integer: {
        std::optional<double> n = parse_number(v);
        if (!n || *n != std::floor(*n) || *n < INT_MIN || *n > INT_MAX)
          throw_error(cli, "--param \"{}\": '{}' is not an integer", declaration, v);
        p.numbers.push_back(*n);
        break;
      }
      default: {
        std::optional<double> n = parse_number(v);
        // A spectrum is either numbers ((wavelength, value) pairs) or one named spectrum/file.
        if (!n && p.type == ParamType::Spectrum && values.size() == 1) {
          p.strings.push_back(v);
          break;
        }
        if (!n) throw_error(cli, "--param \"{}\": '{}' is not a number", declaration, v);
        p.numbers.push_back(*n);
      }
    }
  }
  size_t tuple = tuple_size(p.type);
  if (values.size() % tuple)
    throw_error(cli, "--param \"{}\" needs a multiple of {} values, has {}", declaration, tuple,
                values.size());
  return p;
}

}  // namespace entropic

#include "regress/suite.h"

#include <fmt/format.h>

#include <filesystem>
#include <limits>
#include <set>
#include <toml++/toml.h>

#include "core/error.h"
#include "core/file_path.h"

namespace entropic {

namespace {

// Where errors point: the suite file and a line (TOML's columns add nothing to a short file).
class SuiteReader {
 public:
  explicit SuiteReader(std::string path) : path_(std::move(path)), file_(source_file(path_)) {}

  Suite read() {
    std::string text;
    try {
      text = read_file(path_);
    } catch (const FileReadError& e) {
      throw_error(FileLoc{}, "cannot read suite file '{}': {}", path_, e.what());
    }
    toml::table root;
    try {
      root = toml::parse(text, path_);
    } catch (const toml::parse_error& e) {
      throw_error(at(e.source().begin.line), "{}", e.description());
    }
    const std::string folder = std::filesystem::path(path_).parent_path().string();

    // Root keys are every case's defaults: read them into a case first, then copy it.
    SuiteCase defaults;
    const toml::array* cases = nullptr;
    for (auto&& [key, node] : root) {
      if (key.str() == "case") {
        cases = node.as_array();
        if (!cases || !cases->is_array_of_tables())
          fail(node, "'case' must be an array of tables: write each case as [[case]]");
        continue;
      }
      if (!read_setting(defaults, key.str(), node))
        fail(node, "unknown key '{}' for the suite's defaults; valid keys: case, {}", key.str(),
             setting_keys());
    }
    if (!cases || cases->empty())
      throw_error(at(1), "the suite has no cases (add a [[case]] table with name, scene and "
                         "reference)");

    Suite suite{path_, {}};
    std::set<std::string> names;
    for (const toml::node& node : *cases) {
      const toml::table& table = *node.as_table();
      SuiteCase c = defaults;
      c.line = int(table.source().begin.line);
      bool has_scene = false, has_reference = false;
      for (auto&& [key, value] : table) {
        const std::string k(key.str());
        if (k == "name") {
          c.name = string_value(value, k);
          if (c.name.empty() || c.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJ"
                                                         "KLMNOPQRSTUVWXYZ0123456789._-") !=
                                    std::string::npos)
            fail(value, "case name '{}' must be letters, digits, '.', '_' or '-' (it names "
                        "the report's files)", c.name);
        } else if (k == "scene") {
          c.scene = resolve_path(folder, string_value(value, k));
          has_scene = true;
        } else if (k == "reference") {
          c.reference = resolve_path(folder, string_value(value, k));
          has_reference = true;
        } else if (!read_setting(c, k, value)) {
          fail(value, "unknown key '{}' for a case; valid keys: name, scene, reference, {}", k,
               setting_keys());
        }
      }
      if (c.name.empty()) throw_error(at(c.line), "this case has no name");
      if (!has_scene) throw_error(at(c.line), "case '{}' has no scene", c.name);
      if (!has_reference) throw_error(at(c.line), "case '{}' has no reference", c.name);
      if (!names.insert(c.name).second)
        throw_error(at(c.line), "a second case named '{}'", c.name);
      // The reference has the case's resolution, whatever else it is rendered with.
      if (c.overrides.resolution) c.reference_overrides.resolution = c.overrides.resolution;
      suite.cases.push_back(std::move(c));
    }
    return suite;
  }

 private:
  FileLoc at(uint32_t line) const { return FileLoc{file_, int(line), 0}; }

  template <typename... Args>
  [[noreturn]] void fail(const toml::node& node, fmt::format_string<Args...> f, Args&&... args) const {
    throw_error(at(node.source().begin.line), f, std::forward<Args>(args)...);
  }

  static std::string setting_keys() {
    return "spp, seed, seeds, resolution, sampler, criterion, scheme, threshold, targetspp, "
           "integrator, solver, oracle, lines, rays, epsilon, targetelements, diffuse_only, "
           "params, bounds, reference_render";
  }

  // A key that both the defaults and a case may set; false if `key` is none of them.
  bool read_setting(SuiteCase& c, std::string_view key, const toml::node& value) const {
    if (key == "seed") {
      c.seeds = {int_value(value, key, 0)};
    } else if (key == "seeds") {
      const toml::array* seeds = value.as_array();
      if (!seeds || seeds->empty()) fail(value, "'seeds' must be a non-empty array of integers");
      c.seeds.clear();
      for (const toml::node& s : *seeds) c.seeds.push_back(int_value(s, key, 0));
    } else if (key == "bounds") {
      read_bounds(c.bounds, value);
    } else if (key == "reference_render") {
      const toml::table* table = value.as_table();
      if (!table) fail(value, "'reference_render' must be a table of render settings");
      c.renders_reference = true;
      for (auto&& [k, v] : *table)
        if (!read_override(c.reference_overrides, k.str(), v))
          fail(v, "unknown key '{}' in reference_render; valid keys: {}", k.str(),
               override_keys());
    } else {
      return read_override(c.overrides, key, value);
    }
    return true;
  }

  static std::string override_keys() {
    return "spp, seed, resolution, sampler, criterion, scheme, threshold, targetspp, integrator, "
           "solver, oracle, lines, rays, epsilon, targetelements, diffuse_only, params";
  }

  // The settings of `entropic render`'s options of the same names.
  bool read_override(SceneOverrides& o, std::string_view key, const toml::node& value) const {
    if (key == "spp") o.spp = int_value(value, key, 1);
    else if (key == "seed") o.seed = int_value(value, key, 0);
    else if (key == "resolution") {
      const toml::array* r = value.as_array();
      if (!r || r->size() != 2) fail(value, "'resolution' must be [width, height]");
      o.resolution = std::array<int, 2>{int_value(*r->get(0), key, 1), int_value(*r->get(1), key, 1)};
    } else if (key == "sampler") o.sampler = string_value(value, key);
    else if (key == "criterion") o.criterion = string_value(value, key);
    else if (key == "scheme") o.scheme = string_value(value, key);
    else if (key == "threshold") o.threshold = float(number_value(value, key));
    else if (key == "targetspp") o.targetspp = float(number_value(value, key));
    else if (key == "integrator") o.integrator = string_value(value, key);
    else if (key == "solver") o.solver = string_value(value, key);
    else if (key == "oracle") o.oracle = string_value(value, key);
    else if (key == "lines") o.lines = int_value(value, key, 1);
    else if (key == "rays") o.rays = int_value(value, key, 1);
    else if (key == "targetelements") o.targetelements = int_value(value, key, 1);
    else if (key == "epsilon") o.epsilon = float(number_value(value, key));
    else if (key == "diffuse_only") {
      if (!value.is_boolean()) fail(value, "'diffuse_only' must be true or false");
      o.diffuse_only = *value.value<bool>();
    } else if (key == "params") read_params(o, value);
    else return false;
    return true;
  }

  // params = { "integer maxdepth" = 100, "rgb L" = [1, 1, 1] }: `--param` as a table, typed
  // and checked when the scene is built. A case's entry replaces the default's of that name.
  void read_params(SceneOverrides& o, const toml::node& value) const {
    const toml::table* table = value.as_table();
    if (!table) fail(value, "'params' must be a table such as {{ \"integer maxdepth\" = 5 }}");
    for (auto&& [declaration, v] : *table) {
      std::vector<std::string> words;
      if (const toml::array* list = v.as_array())
        for (const toml::node& item : *list) words.push_back(param_word(item));
      else
        words.push_back(param_word(v));
      const std::string name(declaration.str());
      std::erase_if(o.params, [&](const ParamOverride& p) { return p.declaration == name; });
      o.params.push_back({name, std::move(words)});
    }
  }

  std::string param_word(const toml::node& v) const {
    if (auto s = v.value_exact<std::string>()) return *s;
    if (auto i = v.value_exact<int64_t>()) return std::to_string(*i);
    if (auto d = v.value_exact<double>()) return fmt::format("{}", *d);
    if (auto b = v.value_exact<bool>()) return *b ? "true" : "false";
    fail(v, "a parameter value must be a string, number, boolean or an array of them");
  }

  void read_bounds(Bounds& b, const toml::node& value) const {
    const toml::table* table = value.as_table();
    if (!table) fail(value, "'bounds' must be a table such as {{ psnr_p_min = 30 }}");
    for (auto&& [k, v] : *table) {
      const std::string_view key = k.str();
      const double x = number_value(v, key);
      if (key == "psnr_p_min") b.psnr_p_min = x;
      else if (key == "rmse_p_max") b.rmse_p_max = x;
      else if (key == "mse_relative_max") b.mse_relative_max = x;
      else if (key == "mean_bias_max") b.mean_bias_max = x;
      else fail(v, "unknown bound '{}'; valid bounds: psnr_p_min, rmse_p_max, mse_relative_max, "
                   "mean_bias_max", key);
      if (key != "psnr_p_min" && x < 0) fail(v, "bound '{}' must be at least 0, got {}", key, x);
    }
  }

  std::string string_value(const toml::node& v, std::string_view key) const {
    auto s = v.value_exact<std::string>();
    if (!s) fail(v, "'{}' must be a string", key);
    return *s;
  }

  int int_value(const toml::node& v, std::string_view key, int64_t min) const {
    auto i = v.value_exact<int64_t>();
    if (!i) fail(v, "'{}' must be an integer", key);
    if (*i < min || *i > std::numeric_limits<int>::max())
      fail(v, "'{}' must be from {} to {}, got {}", key, min, std::numeric_limits<int>::max(), *i);
    return int(*i);
  }

  double number_value(const toml::node& v, std::string_view key) const {
    if (auto i = v.value_exact<int64_t>()) return double(*i);
    auto d = v.value_exact<double>();
    if (!d || std::isnan(*d)) fail(v, "'{}' must be a number", key);
    return *d;
  }

  std::string path_;
  std::shared_ptr<const SourceFile> file_;
};

}  // namespace

Suite read_suite(const std::string& path) { return SuiteReader(path).read(); }

}  // namespace entropic

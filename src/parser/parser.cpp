#include "parser/parser.h"

#include <filesystem>
#include <vector>

#include "core/file_path.h"
#include "parser/param_list.h"
#include "parser/scene_importer.h"
#include "parser/tokenizer.h"

namespace entropic {

namespace {

class Parser {
 public:
  Parser(ParserTarget& target, std::string search_directory, const ImportOptions& options)
      : target_(target), search_directory_(std::move(search_directory)), options_(options) {}

  // Reads `path` (pbrt, or a format with a registered importer); `requested_at` is where it
  // was named, which its locations keep as their include chain.
  void read_file(const std::string& path, const FileLoc& requested_at);
  void read_text(const std::string& text, const std::string& filename);

 private:
  void read_tokens(Tokenizer& tokens);
  void directive(const Token& d, Tokenizer& tokens);
  void include(const Token& d, Tokenizer& tokens, bool is_import);

  std::string read_string(Tokenizer& tokens, const Token& d);
  double read_number(Tokenizer& tokens, const Token& d);
  std::array<double, 16> read_matrix(Tokenizer& tokens, const Token& d);
  ParamDict read_params(Tokenizer& tokens, const Token& d);

  ParserTarget& target_;
  std::string search_directory_;
  const ImportOptions& options_;
  std::vector<std::filesystem::path> open_files_;  // being read now, to detect include cycles
  bool warned_transform_begin_ = false;
};

std::filesystem::path canonical_or_same(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? std::filesystem::path(path) : p;
}

void Parser::read_file(const std::string& path, const FileLoc& requested_at) {
  if (const SceneImporter* importer = find_scene_importer(path, requested_at)) {
    (*importer)(path, target_, requested_at, options_);
    return;
  }
  std::filesystem::path canonical = canonical_or_same(path);
  for (const auto& open : open_files_)
    if (open == canonical)
      throw_error(requested_at, "include cycle: '{}' is already being read", path);
  Tokenizer tokens = Tokenizer::from_file(path, requested_at);
  open_files_.push_back(canonical);
  read_tokens(tokens);
  open_files_.pop_back();
}

void Parser::read_text(const std::string& text, const std::string& filename) {
  Tokenizer tokens(text, source_file(filename));
  open_files_.push_back(canonical_or_same(filename));
  read_tokens(tokens);
  open_files_.pop_back();
}

void Parser::read_tokens(Tokenizer& tokens) {
  while (true) {
    Token d = tokens.next();
    if (d.kind == TokenKind::End) return;
    if (d.kind != TokenKind::Identifier)
      throw_error(d.loc, "expected a directive, found {}", describe(d));
    directive(d, tokens);
  }
}

std::string Parser::read_string(Tokenizer& tokens, const Token& d) {
  Token t = tokens.next();
  if (t.kind != TokenKind::String)
    throw_error(t.loc, "{} expects a quoted string, found {}", d.text, describe(t));
  return t.text;
}

double Parser::read_number(Tokenizer& tokens, const Token& d) {
  Token t = tokens.next();
  if (t.kind != TokenKind::Number)
    throw_error(t.loc, "{} expects a number, found {}", d.text, describe(t));
  return t.number;
}

// 16 numbers, optionally in brackets.
std::array<double, 16> Parser::read_matrix(Tokenizer& tokens, const Token& d) {
  bool bracketed = tokens.peek().kind == TokenKind::OpenBracket;
  if (bracketed) tokens.next();
  std::array<double, 16> m;
  for (double& v : m) v = read_number(tokens, d);
  if (bracketed) {
    Token t = tokens.next();
    if (t.kind != TokenKind::CloseBracket)
      throw_error(t.loc, "{} expects ']' after 16 numbers, found {}", d.text, describe(t));
  }
  return m;
}

ParamDict Parser::read_params(Tokenizer& tokens, const Token& d) {
  return ParamDict(read_parameter_list(tokens), d.loc);
}

void Parser::include(const Token& d, Tokenizer& tokens, bool is_import) {
  std::string path = resolve_path(search_directory_, read_string(tokens, d));
  // entropic reads Import in place like Include (pbrt-v4 may parse it in parallel).
  if (!is_import) {
    target_.include_file(path, d.loc);
    read_file(path, d.loc);
    return;
  }
  target_.import_begin(path, d.loc);
  read_file(path, d.loc);
  target_.import_end(d.loc);
}

void Parser::directive(const Token& d, Tokenizer& tokens) {
  const std::string& n = d.text;
  const FileLoc& loc = d.loc;
  ParserTarget& t = target_;
  auto str = [&] { return read_string(tokens, d); };
  auto num = [&] { return read_number(tokens, d); };
  auto params = [&] { return read_params(tokens, d); };

  if (n == "AttributeBegin") {
    t.attribute_begin(loc);
  } else if (n == "AttributeEnd") {
    t.attribute_end(loc);
  } else if (n == "Attribute") {
    std::string target = str();
    t.attribute(target, params(), loc);
  } else if (n == "ActiveTransform") {
    Token w = tokens.next();
    if (w.kind == TokenKind::Identifier && w.text == "StartTime")
      t.active_transform(ActiveTransformKind::StartTime, loc);
    else if (w.kind == TokenKind::Identifier && w.text == "EndTime")
      t.active_transform(ActiveTransformKind::EndTime, loc);
    else if (w.kind == TokenKind::Identifier && w.text == "All")
      t.active_transform(ActiveTransformKind::All, loc);
    else
      throw_error(w.loc, "ActiveTransform expects StartTime, EndTime or All, found {}",
                  describe(w));
  } else if (n == "AreaLightSource") {
    std::string name = str();
    t.area_light_source(name, params(), loc);
  } else if (n == "Accelerator") {
    std::string name = str();
    t.accelerator(name, params(), loc);
  } else if (n == "ConcatTransform") {
    t.concat_transform(read_matrix(tokens, d), loc);
  } else if (n == "CoordinateSystem") {
    t.coordinate_system(str(), loc);
  } else if (n == "CoordSysTransform") {
    t.coord_sys_transform(str(), loc);
  } else if (n == "ColorSpace") {
    t.color_space(str(), loc);
  } else if (n == "Camera") {
    std::string name = str();
    t.camera(name, params(), loc);
  } else if (n == "Film") {
    std::string name = str();
    t.film(name, params(), loc);
  } else if (n == "Identity") {
    t.identity(loc);
  } else if (n == "Include" || n == "Import") {
    include(d, tokens, n == "Import");
  } else if (n == "Integrator") {
    std::string name = str();
    t.integrator(name, params(), loc);
  } else if (n == "LightSource") {
    std::string name = str();
    t.light_source(name, params(), loc);
  } else if (n == "LookAt") {
    double v[9];
    for (double& x : v) x = num();
    t.look_at(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], loc);
  } else if (n == "MakeNamedMaterial") {
    std::string name = str();
    t.make_named_material(name, params(), loc);
  } else if (n == "MakeNamedMedium") {
    std::string name = str();
    t.make_named_medium(name, params(), loc);
  } else if (n == "Material") {
    std::string type = str();
    t.material(type, params(), loc);
  } else if (n == "MediumInterface") {
    std::string inside = str();
    // One name means the same medium on both sides.
    std::string outside = tokens.peek().kind == TokenKind::String ? str() : inside;
    t.medium_interface(inside, outside, loc);
  } else if (n == "NamedMaterial") {
    t.named_material(str(), loc);
  } else if (n == "ObjectBegin") {
    t.object_begin(str(), loc);
  } else if (n == "ObjectEnd") {
    t.object_end(loc);
  } else if (n == "ObjectInstance") {
    t.object_instance(str(), loc);
  } else if (n == "Option") {
    t.option(read_parameter(tokens), loc);
  } else if (n == "PixelFilter") {
    std::string name = str();
    t.pixel_filter(name, params(), loc);
  } else if (n == "ReverseOrientation") {
    t.reverse_orientation(loc);
  } else if (n == "Rotate") {
    double angle = num(), x = num(), y = num(), z = num();
    t.rotate(angle, x, y, z, loc);
  } else if (n == "Shape") {
    std::string name = str();
    t.shape(name, params(), loc);
  } else if (n == "Sampler") {
    std::string name = str();
    t.sampler(name, params(), loc);
  } else if (n == "Scale") {
    double x = num(), y = num(), z = num();
    t.scale(x, y, z, loc);
  } else if (n == "TransformBegin" || n == "TransformEnd") {
    if (!warned_transform_begin_) {
      warn(loc,
           "TransformBegin/TransformEnd are deprecated (pbrt-v3); use AttributeBegin/"
           "AttributeEnd");
      warned_transform_begin_ = true;
    }
    if (n == "TransformBegin")
      t.transform_begin(loc);
    else
      t.transform_end(loc);
  } else if (n == "Transform") {
    t.transform(read_matrix(tokens, d), loc);
  } else if (n == "Translate") {
    double x = num(), y = num(), z = num();
    t.translate(x, y, z, loc);
  } else if (n == "TransformTimes") {
    double start = num(), end = num();
    t.transform_times(start, end, loc);
  } else if (n == "Texture") {
    std::string name = str(), type = str(), texture_class = str();
    t.texture(name, type, texture_class, params(), loc);
  } else if (n == "WorldBegin") {
    t.world_begin(loc);
  } else if (n == "WorldEnd") {
    // pbrt-v3 ended the world block explicitly; pbrt-v4 ends it at the end of the file.
  } else {
    throw_error(loc, "unknown directive '{}'", n);
  }
}

}  // namespace

std::string scene_search_directory(const std::string& main_file) {
  return std::filesystem::path(main_file).parent_path().string();
}

void parse_file(const std::string& path, ParserTarget& target, const ImportOptions& options) {
  Parser parser(target, scene_search_directory(path), options);
  parser.read_file(path, FileLoc{});
  target.end_of_files();
}

void parse_string(const std::string& text, ParserTarget& target, const std::string& filename,
                  const ImportOptions& options) {
  Parser parser(target, scene_search_directory(filename), options);
  parser.read_text(text, filename);
  target.end_of_files();
}

}  // namespace entropic

#include "cmd/convert_command.h"

#include <fmt/format.h>

#include <memory>

#include "cmd/import_options.h"
#include "mgf/pbrt_writer.h"
#include "parser/parser.h"

namespace entropic {

namespace {

struct ConvertArgs {
  std::string input, output;
  ImportOptions import;
};

}  // namespace

CLI::App* add_convert_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand("convert", "Write a scene (.mgf or .pbrt) as pbrt-v4 + PLY");
  cmd->add_option("input", args->input, "scene file")->required();
  cmd->add_option("--output,-o", args->output, "pbrt file to write")->required();
  add_import_options(cmd, args->import);
  run = [args] {
    PbrtWriter writer(args->output);
    parse_file(args->input, writer, args->import);
    fmt::print(stderr, "entropic: {} -> {}\n", args->input, args->output);
    return 0;
  };
  return cmd;
}

}  // namespace entropic

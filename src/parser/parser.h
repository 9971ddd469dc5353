// The pbrt-v4 scene-description front end: reads scene files (following Include and Import)
// and calls a ParserTarget for every directive.
#pragma once

#include <string>

#include "parser/parser_target.h"
#include "parser/scene_importer.h"

namespace entropic {

// Reads the main scene file and every file it includes, then calls target.end_of_files().
// Include/Import names resolve against the main file's folder, as in pbrt-v4. Files in other
// formats (the main file, or included ones) go to their importers with `options`.
void parse_file(const std::string& path, ParserTarget& target,
                const ImportOptions& options = {});

// The same for scene text held in memory; `filename` names it in messages, and its folder
// is where Include/Import names resolve.
void parse_string(const std::string& text, ParserTarget& target,
                  const std::string& filename = "<string>", const ImportOptions& options = {});

// The folder scene-relative file names resolve against: that of the main scene file.
std::string scene_search_directory(const std::string& main_file);

}  // namespace entropic

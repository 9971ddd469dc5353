// The bad-input suite (issue 12): every case in test/bad-input/cases.txt runs entropic on a
// malformed file or command line and must exit with status 1, print its exact error line,
// and leave no output file behind. Cases run in test/bad-input, so messages show the short
// relative names.
//
// cases.txt: blocks of three lines,
//     == <case name>
//     <arguments>          ({out} is a scratch folder that must stay empty)
//     <the exact error line expected among the output's lines>
// with '#' comments and blank lines between blocks.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.h"

namespace entropic::test {
namespace {

const std::string kCaseFolder = std::string(ENTROPIC_SOURCE_DIR) + "/test/bad-input";

struct BadInputCase {
  std::string name, arguments, expected;
};

// ctest lists the case by its name, not by its bytes.
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

std::vector<BadInputCase> read_cases() {
  std::ifstream in(kCaseFolder + "/cases.txt");
  std::vector<BadInputCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!line.starts_with("== ")) {
      cases.push_back({"malformed_line_" + std::to_string(cases.size()), "", line});
      continue;
    }
    BadInputCase c{line.substr(3), "", ""};
    std::getline(in, c.arguments);
    std::getline(in, c.expected);
    cases.push_back(std::move(c));
  }
  return cases;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

class BadInput : public testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, ExitsWithItsMessageAndWritesNothing) {
  const BadInputCase& c = GetParam();
  ASSERT_FALSE(c.arguments.empty()) << "cases.txt: a line outside a case block: " << c.expected;
  fs::path out = scratch_dir("bad_input_" + c.name);
  std::string arguments = replace_all(c.arguments, "{out}", out.string());
  // Renders get an output file so that a render that wrongly succeeds shows up as a file.
  if (arguments.starts_with("render ") && arguments.find("--outfile") == std::string::npos)
    arguments += fmt::format(" --outfile {}/out.exr", out.string());
  Result r = run_in(kCaseFolder, arguments);
  EXPECT_EQ(r.status, 1) << r.output;
  std::string expected = replace_all(c.expected, "{out}", out.string());
  std::istringstream lines(r.output);
  bool found = false;
  for (std::string line; std::getline(lines, line);) found = found || line == expected;
  EXPECT_TRUE(found) << "expected the line\n  " << expected << "\nin\n" << r.output;
  EXPECT_TRUE(fs::is_empty(out)) << "output left behind in " << out;
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, testing::ValuesIn(read_cases()),
                         [](const testing::TestParamInfo<BadInputCase>& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace entropic::test

#include "regress/junit.h"

#include <fmt/format.h>

#include <filesystem>

namespace entropic {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string junit_xml(const SuiteResult& r) {
  const std::string suite = xml_escape(std::filesystem::path(r.suite).filename().string());
  std::string xml = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"entropic regress\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" "
      "time=\"{3:.3f}\">\n"
      "  <testsuite name=\"{4}\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" skipped=\"0\" "
      "time=\"{3:.3f}\">\n",
      r.cases.size(), r.count(CaseStatus::Failed), r.count(CaseStatus::Error), r.seconds, suite);
  for (const CaseResult& c : r.cases) {
    xml += fmt::format("    <testcase name=\"{}\" classname=\"regress\" time=\"{:.3f}\">\n",
                       xml_escape(c.name), c.seconds);
    std::vector<std::string> all, missed;
    for (const BoundCheck& b : c.checks) {
      all.push_back(format_check(b));
      if (!b.passed) missed.push_back(format_check(b));
    }
    if (c.status == CaseStatus::Failed)
      xml += fmt::format("      <failure message=\"{0}\" type=\"bounds\">{0}</failure>\n",
                         xml_escape(fmt::format("{}", fmt::join(missed, ", "))));
    if (c.status == CaseStatus::Error)
      xml += fmt::format("      <error message=\"{0}\" type=\"error\">{0}</error>\n",
                         xml_escape(c.message));
    if (!all.empty())
      xml += fmt::format("      <system-out>{}</system-out>\n",
                         xml_escape(fmt::format("{}", fmt::join(all, "\n"))));
    xml += "    </testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace entropic

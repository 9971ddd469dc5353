#include "regress/results_json.h"

#include <cctype>

namespace entropic {

namespace {

// The metrics under the names `entropic diff --json` gives them, from the same function.
nlohmann::json metrics_json(const ImageMetrics& m) { return nlohmann::json::parse(format_metrics_json(m)); }

std::string lower(std::string s) {
  for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

nlohmann::json results_json(const SuiteResult& result) {
  nlohmann::json cases = nlohmann::json::array();
  for (const CaseResult& c : result.cases) {
    nlohmann::json bounds = nlohmann::json::array();
    for (const BoundCheck& b : c.checks)
      bounds.push_back({{"metric", b.metric}, {"key", b.key}, {"at_least", b.at_least},
                        {"limit", b.limit}, {"value", b.value}, {"passed", b.passed}});
    nlohmann::json runs = nlohmann::json::array();
    for (const RunResult& r : c.runs)
      runs.push_back({{"seed", r.seed ? nlohmann::json(*r.seed) : nlohmann::json()},
                      {"seconds", r.seconds}, {"spp", r.spp}, {"metrics", metrics_json(r.metrics)}});
    nlohmann::json entry = {{"name", c.name}, {"status", lower(status_word(c.status))},
                            {"scene", c.scene}, {"reference", c.reference},
                            {"message", c.message}, {"seconds", c.seconds},
                            {"width", c.width}, {"height", c.height}, {"spp", c.spp},
                            {"adaptive", c.adaptive}, {"bounds", bounds}, {"runs", runs}};
    entry["metrics"] = c.status == CaseStatus::Error ? nlohmann::json() : metrics_json(c.metrics);
    cases.push_back(std::move(entry));
  }
  return {{"suite", result.suite},
          {"seconds", result.seconds},
          {"summary", {{"cases", result.cases.size()},
                       {"passed", result.count(CaseStatus::Passed)},
                       {"failed", result.count(CaseStatus::Failed)},
                       {"errors", result.count(CaseStatus::Error)}}},
          {"cases", cases}};
}

}  // namespace entropic

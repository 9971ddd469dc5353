#include "regress/compare.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>

#include "core/file_path.h"

namespace entropic {

namespace {

constexpr double kPrecision = 0.01;  // dB: changes below it are not shown by the report
constexpr double kNoiseFactor = 2;   // a change beyond twice its standard deviation counts

struct Runs {
  std::string status, message;
  std::vector<double> psnr;  // per seed; null (identical images) is +inf
};

Runs case_runs(const nlohmann::json& c) {
  Runs r;
  r.status = c.at("status").get<std::string>();
  r.message = c.value("message", "");
  for (const nlohmann::json& run : c.at("runs")) {
    const nlohmann::json& p = run.at("metrics").at("psnr_p");
    r.psnr.push_back(p.is_null() ? std::numeric_limits<double>::infinity() : p.get<double>());
  }
  return r;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

double sample_variance(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / double(v.size() - 1);
}

std::map<std::string, Runs> cases_by_name(const nlohmann::json& results, std::vector<std::string>& order) {
  std::map<std::string, Runs> cases;
  for (const nlohmann::json& c : results.at("cases")) {
    const std::string name = c.at("name").get<std::string>();
    order.push_back(name);
    cases[name] = case_runs(c);
  }
  return cases;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

Comparison compare_results(const nlohmann::json& a, const nlohmann::json& b) {
  Comparison result;
  try {
    std::vector<std::string> order_a, order_b;
    const std::map<std::string, Runs> cases_a = cases_by_name(a, order_a);
    const std::map<std::string, Runs> cases_b = cases_by_name(b, order_b);
    for (const std::string& name : order_a)
      if (!cases_b.count(name)) result.only_a.push_back(name);
    for (const std::string& name : order_b) {
      auto it = cases_a.find(name);
      if (it == cases_a.end()) {
        result.only_b.push_back(name);
        continue;
      }
      const Runs& ra = it->second;
      const Runs& rb = cases_b.at(name);
      if (ra.psnr.empty() || rb.psnr.empty()) {
        const Runs& bad = ra.psnr.empty() ? ra : rb;
        result.errors.push_back(fmt::format("{} (error in {}: {})", name,
                                            ra.psnr.empty() ? "A" : "B", first_line(bad.message)));
        continue;
      }
      CaseChange c{name, ra.status, rb.status, mean(ra.psnr), mean(rb.psnr),
                   int(ra.psnr.size()), int(rb.psnr.size()), std::nullopt, Verdict::Unchanged};
      const double delta = c.psnr_b == c.psnr_a ? 0 : c.psnr_b - c.psnr_a;  // inf - inf: 0
      if (ra.psnr.size() > 1 && rb.psnr.size() > 1)
        c.noise = std::sqrt(sample_variance(ra.psnr) / double(ra.psnr.size()) +
                            sample_variance(rb.psnr) / double(rb.psnr.size()));
      const bool moved = c.noise ? std::abs(delta) > kNoiseFactor * *c.noise
                                 : std::abs(delta) >= kPrecision;
      if (moved)
        c.verdict = delta > 0 ? Verdict::Better : Verdict::Worse;
      else
        c.verdict = c.noise ? Verdict::WithinNoise : Verdict::Unchanged;
      result.changes.push_back(c);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("not a results file of entropic regress: {}", e.what()));
  }
  return result;
}

std::string format_comparison(const Comparison& c, const std::string& a_name,
                              const std::string& b_name) {
  size_t width = 0;
  for (const CaseChange& ch : c.changes) width = std::max(width, ch.name.size());
  std::string out = fmt::format("compare: {} (A) -> {} (B), {} cases compared\n", a_name, b_name,
                                c.changes.size());
  const std::pair<Verdict, const char*> groups[] = {{Verdict::Worse, "worse"},
                                                    {Verdict::Better, "better"},
                                                    {Verdict::WithinNoise, "within noise"},
                                                    {Verdict::Unchanged, "unchanged"}};
  for (const auto& [verdict, title] : groups) {
    std::string lines;
    int n = 0;
    for (const CaseChange& ch : c.changes) {
      if (ch.verdict != verdict) continue;
      ++n;
      const double delta = ch.psnr_b == ch.psnr_a ? 0 : ch.psnr_b - ch.psnr_a;
      std::string noise = ch.noise ? fmt::format(", {:.1f}x the noise {:.3f} dB over {} and {} seeds",
                                                 *ch.noise > 0 ? std::abs(delta) / *ch.noise : 0,
                                                 *ch.noise, ch.seeds_a, ch.seeds_b)
                                   : ", one seed: no noise estimate";
      std::string status = ch.status_a == ch.status_b ? ch.status_b : ch.status_a + " -> " + ch.status_b;
      lines += fmt::format("  {:<{}}  PSNRp {:.2f} -> {:.2f} dB ({:+.2f} dB{})  {}\n", ch.name, width,
                           ch.psnr_a, ch.psnr_b, delta, noise, status);
    }
    out += fmt::format("{} ({}):\n{}", title, n, lines);
  }
  if (!c.only_a.empty()) out += fmt::format("only in {}: {}\n", a_name, fmt::join(c.only_a, ", "));
  if (!c.only_b.empty()) out += fmt::format("only in {}: {}\n", b_name, fmt::join(c.only_b, ", "));
  for (const std::string& e : c.errors) out += fmt::format("not compared: {}\n", e);
  return out;
}

nlohmann::json read_results_file(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const FileReadError& e) {
    throw std::runtime_error(fmt::format("cannot read '{}': {}", path, e.what()));
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: not JSON: {}", path, e.what()));
  }
}

}  // namespace entropic

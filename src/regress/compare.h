// `entropic regress --compare A.json B.json`: which cases got better or worse between two runs
// of a suite, the way to judge a change to a criterion or an oracle.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace entropic {

enum class Verdict { Better, Worse, WithinNoise, Unchanged };

struct CaseChange {
  std::string name;
  std::string status_a, status_b;  // "pass", "fail", "error"
  double psnr_a = 0, psnr_b = 0;   // PSNRp, mean over each run's seeds (inf: identical images)
  int seeds_a = 0, seeds_b = 0;
  // The standard deviation of psnr_b - psnr_a from the seeds' spread, sqrt(sA²/nA + sB²/nB)
  // with the sample variances; none unless both runs have at least two seeds.
  std::optional<double> noise;
  Verdict verdict = Verdict::Unchanged;
};

struct Comparison {
  std::vector<CaseChange> changes;  // cases judged in both runs, in B's order
  std::vector<std::string> only_a, only_b, errors;  // errors: an ERROR case in either run
};

// A case is better or worse when its PSNRp moved by more than twice the noise, within noise
// otherwise; without a noise estimate, when it moved by 0.01 dB or more (the report's
// precision), unchanged otherwise. Throws std::runtime_error for a file that is not a results
// file.
Comparison compare_results(const nlohmann::json& a, const nlohmann::json& b);

// The comparison as text: worse cases first, then better, within noise, unchanged, and the
// cases only one run has.
std::string format_comparison(const Comparison& c, const std::string& a_name,
                              const std::string& b_name);

// Reads a results.json file; throws std::runtime_error naming it.
nlohmann::json read_results_file(const std::string& path);

}  // namespace entropic

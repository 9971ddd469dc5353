// What a suite run measured: per case its renders' metrics against its bounds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "image/metrics.h"
#include "regress/bounds.h"

namespace entropic {

struct RunResult {  // one render of a case
  std::optional<int> seed;  // none: the scene's own
  ImageMetrics metrics;
  double seconds = 0;  // render time
  double spp = 0;      // samples per pixel, the mean when adaptive
};

enum class CaseStatus { Passed, Failed, Error };
const char* status_word(CaseStatus status);  // "pass", "FAIL", "ERROR"

struct CaseResult {
  std::string name, scene, reference;
  CaseStatus status = CaseStatus::Error;
  std::string message;  // why an ERROR case could not be judged (a scene error, a missing file)
  std::vector<RunResult> runs;
  ImageMetrics metrics;  // the mean over the runs, which the bounds judge
  std::vector<BoundCheck> checks;
  double seconds = 0;  // the case's wall time: scene build, renders, comparisons
  int width = 0, height = 0;
  double spp = 0;  // mean samples per pixel over the runs
  bool adaptive = false;
  // For the report, when kept: the first run's render (with its "spp" channel when adaptive)
  // and the reference.
  Image render, reference_image;
};

struct SuiteResult {
  std::string suite;  // the suite file
  std::vector<CaseResult> cases;
  double seconds = 0;
  int count(CaseStatus status) const;
};

}  // namespace entropic

#include "regress/results.h"

#include <algorithm>

namespace entropic {

const char* status_word(CaseStatus status) {
  switch (status) {
    case CaseStatus::Passed: return "pass";
    case CaseStatus::Failed: return "FAIL";
    case CaseStatus::Error: return "ERROR";
  }
  return "?";
}

int SuiteResult::count(CaseStatus status) const {
  return int(std::count_if(cases.begin(), cases.end(),
                           [&](const CaseResult& c) { return c.status == status; }));
}

}  // namespace entropic

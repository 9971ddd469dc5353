// A case's metrics against its pass bounds.
#pragma once

#include <string>
#include <vector>

#include "image/metrics.h"
#include "regress/suite.h"

namespace entropic {

struct BoundCheck {
  std::string metric;  // "PSNRp", "RMSEp", "relMSE", "|bias|"
  std::string key;     // the suite file's name of the bound ("psnr_p_min", ...)
  bool at_least = false;  // the value must be >= limit (else <= limit)
  double limit = 0;
  double value = 0;
  bool passed = false;
};

// One check per bound the case sets, in the order PSNRp, RMSEp, relMSE, |bias|. A value passes
// when it lies on the bound or on its good side; NaN never passes.
std::vector<BoundCheck> check_bounds(const Bounds& bounds, const ImageMetrics& metrics);

// "PSNRp 35.21 >= 33.50" or "RMSEp 6.10 > 5.00" (the relation that holds), with more
// decimals when two would not tell the value from the bound.
std::string format_check(const BoundCheck& check);

}  // namespace entropic

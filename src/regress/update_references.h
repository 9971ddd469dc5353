// `entropic regress SUITE --update-references`: renders the references anew at each case's
// reference settings and says what changed by how much.
#pragma once

#include <cstdio>
#include <string>

#include "regress/suite.h"

namespace entropic {

// Whether the environment says this is CI (CI=true), where references must not change.
bool running_in_ci();

// Renders every reference the cases `only` selects once (cases may share one), writes it
// (under a temporary name, then renamed), and prints a line per reference to `out`: its
// metrics against the image it replaces, or that it is new (references of cases without
// reference_render are left alone, with a line that says so). Throws std::runtime_error when
// running_in_ci(), and SceneError when two cases render one reference with different settings.
// Returns the number of references that could not be rendered (their lines say why).
int update_references(const Suite& suite, const std::string& only, bool quiet, std::FILE* out);

}  // namespace entropic

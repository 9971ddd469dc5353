// `entropic regress --report DIR`: a page to look at, JUnit XML for CI, JSON with every number.
#pragma once

#include <string>
#include <vector>

#include "image/colormap.h"
#include "regress/results.h"

namespace entropic {

// The pictures of one case beside the page, as file names relative to it.
struct CaseImages {
  std::string reference, render, error, spp;  // spp empty unless the case is adaptive
  HeatmapRange error_range, spp_range;
};

// Writes DIR/index.html (self-contained: inline style, images as PNG files beside it:
// NAME.reference.png, NAME.render.png, NAME.error.png and, for adaptive cases, NAME.spp.png),
// DIR/junit.xml and DIR/results.json, each under a temporary name first. Creates DIR. The
// results must have kept their images (RunSuiteOptions::keep_images).
void write_report(const std::string& dir, const SuiteResult& result);

// The page itself, `images` parallel to result.cases (empty names for ERROR cases).
std::string report_html(const SuiteResult& result, const std::vector<CaseImages>& images);

}  // namespace entropic

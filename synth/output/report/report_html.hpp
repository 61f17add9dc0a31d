// The comparison report: one self-contained HTML page with, for each joint type, its
// drawing at several poses, its psi_max(x) profile (thesis figure 6.7) and configuration-space
// slices at a few rotations (thesis figures 3.5 to 3.8, 4.2), and the comparison table. Every
// figure is inline SVG and the page loads nothing from anywhere, so it opens with no network.
//
// On load, a small script checks that every figure drew (its SVG has a non-empty bounding box)
// and that no script error happened, and says so in <body data-report-status="ok|error: ..."
// data-figures="N" data-figures-shown="M">, which the headless-browser test reads.
#pragma once
#include <string>
#include <vector>

#include "synth/search/compare.hpp"
#include "synth/spec/spec.hpp"
#include "synth/search/synthesize.hpp"

namespace vj {

std::string report_html(const Spec& spec, const std::vector<SynthResult>& results, const std::vector<ComparisonRow>& rows);

}  // namespace vj

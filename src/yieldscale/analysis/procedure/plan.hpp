// The version of the analysis procedure that docs/analysis-plan.md fixes before the data it will
// be applied to (issue #32). Every analysis.json records it ("analysis_plan"); a change to the
// procedure that the plan describes changes the version and the plan's text in the same commit.
#pragma once

namespace ys::analysis {

inline constexpr const char* kAnalysisPlanVersion = "2 (2026-12-25)";

}  // namespace ys::analysis

# Ensemble analysis and finite-size scaling (docs/protocol.md "Ensemble analysis").
add_library(ys_analysis STATIC
  csv_input.cpp
  headline.cpp
  headline_checks.cpp
  headline_correction.cpp
  headline_uncertainty.cpp
  window_rule.cpp
  analysis_json.cpp
  analysis_json_fss.cpp
  analysis_json_headline.cpp
  analyze.cpp
  bootstrap.cpp
  collapse_quality.cpp
  ensemble_stats.cpp
  estimator.cpp
  exponential_gof.cpp
  fss_result.cpp
  flow_profile.cpp
  fss_scan.cpp
  gsl_errors.cpp
  kaplan_meier.cpp
  lm_fit.cpp
  micro.cpp
  nu_j.cpp
  nu_profile.cpp
  nu_profile_block.cpp
  points.cpp
  point_correlation.cpp
  profile_likelihood.cpp
  gp_scaling.cpp
  gp_scaling_json.cpp
  curvature_sigma_c.cpp
  scaling_fit.cpp
  trial_plan.cpp
  reference_check.cpp
  weighted_lsq.cpp
  warning.cpp
  write_analysis.cpp)
target_compile_features(ys_analysis PUBLIC cxx_std_20)
target_include_directories(ys_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
# ys_core: "version" in analysis.json (core/version.hpp).
target_link_libraries(ys_analysis
  PUBLIC ys_core nlohmann_json::nlohmann_json GSL::gsl Threads::Threads
  PRIVATE fmt::fmt ys_warnings)

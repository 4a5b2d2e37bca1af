# Ensemble analysis and finite-size scaling (docs/protocol.md "Ensemble analysis"), in layers
# (scripts/check_rooms.py enforces them): numerics/ (GSL guards, Levenberg-Marquardt, weighted
# least squares, the resampling RNG) <- stats/ (one point: estimators, censoring, the exponential
# test, microstructure, nu_J, the trial record) <- fit/ (the scaling fits, correlation, profiles,
# the GP analysis, the window scan, the trial planner) <- procedure/ (the plan's procedure: window
# rule, bootstrap, headline, warnings, the typed result) <- output/ (analysis.json); the room's
# entry points (analyze, write_analysis, csv_input) at its root.
add_library(ys_analysis STATIC
  numerics/gsl_errors.cpp
  numerics/lm_fit.cpp
  numerics/weighted_lsq.cpp
  stats/ensemble_stats.cpp
  stats/estimator.cpp
  stats/exponential_gof.cpp
  stats/pooled_flow.cpp
  stats/kaplan_meier.cpp
  stats/micro.cpp
  stats/nu_j.cpp
  fit/collapse_quality.cpp
  fit/fss_scan.cpp
  fit/gp_scaling.cpp
  fit/nu_profile.cpp
  fit/point_correlation.cpp
  fit/profile_likelihood.cpp
  fit/reference_check.cpp
  fit/scaling_fit.cpp
  fit/trial_plan.cpp
  procedure/bootstrap.cpp
  procedure/curvature_sigma_c.cpp
  procedure/fss_result.cpp
  procedure/headline.cpp
  procedure/headline_checks.cpp
  procedure/headline_correction.cpp
  procedure/headline_uncertainty.cpp
  procedure/nu_profile_block.cpp
  procedure/points.cpp
  procedure/warning.cpp
  procedure/window_rule.cpp
  output/analysis_json.cpp
  output/analysis_json_fss.cpp
  output/analysis_json_headline.cpp
  output/gp_scaling_json.cpp
  analyze.cpp
  csv_input.cpp
  write_analysis.cpp)
target_compile_features(ys_analysis PUBLIC cxx_std_20)
target_include_directories(ys_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
# ys_core: "version" in analysis.json (core/version.hpp).
target_link_libraries(ys_analysis
  PUBLIC ys_core nlohmann_json::nlohmann_json GSL::gsl Threads::Threads
  PRIVATE fmt::fmt ys_warnings)

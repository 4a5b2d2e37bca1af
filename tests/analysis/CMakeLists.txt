add_executable(test_analysis
  test_analyze.cpp
  test_bootstrap.cpp
  test_point_correlation.cpp
  test_collapse_quality.cpp
  test_ensemble_stats.cpp
  test_pooled_flow.cpp
  test_fss_scan.cpp
  test_kaplan_meier.cpp
  test_nu_profile.cpp
  test_scaling_fit.cpp
  test_window_rule.cpp
  test_headline.cpp
  test_csv_input.cpp
  test_intervals.cpp
  test_trial_plan.cpp
  test_gp_scaling.cpp)
target_link_libraries(test_analysis PRIVATE ys_analysis GTest::gtest_main ys_warnings)
ys_discover_tests(test_analysis analysis SLOW Analyze.SyntheticCampaignEndToEnd)

# Diagnostics for the validation studies (docs/validation.md); not part of the tests.
add_executable(riverbed_profile riverbed_profile.cpp)
target_link_libraries(riverbed_profile PRIVATE ys_engine)
add_executable(shear_profile shear_profile.cpp)
target_link_libraries(shear_profile PRIVATE ys_engine ys_analysis)
# `campaign plan` against the uniform grid on synthetic campaigns (docs/campaigns.md).
add_executable(plan_study plan_study.cpp)
target_link_libraries(plan_study PRIVATE ys_campaign fmt::fmt)

# Validation: the default wall and plate do not slip in flow (docs/boundaries.md; ~2 min).
add_test(NAME validation.boundary_slip
         COMMAND ${PROJECT_SOURCE_DIR}/tests/protocol/boundary_slip.sh $<TARGET_FILE:shear_profile>)
set_tests_properties(validation.boundary_slip PROPERTIES LABELS validation TIMEOUT 900)

# The coverage study of the headline estimate (docs/validation.md "Coverage of the headline
# estimate"): 60 analyses, about 20 minutes on 2 cores; label validation, so not in the release
# test preset (`ctest --preset all -L validation`, or run the script directly).
add_test(NAME validation.coverage
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coverage_study.py --build ${CMAKE_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/coverage)
set_tests_properties(validation.coverage PROPERTIES LABELS validation TIMEOUT 3600)

# docs/tutorial.md run end to end by docs/tutorial.sh: its 832-trial campaign, analyses, report,
# CSV and Python (about 4 minutes on 2 busy cores; needs the Python module, build/python).
add_test(NAME validation.tutorial
  COMMAND ${PROJECT_SOURCE_DIR}/docs/tutorial.sh ${CMAKE_BINARY_DIR})
set_tests_properties(validation.tutorial PROPERTIES LABELS validation TIMEOUT 1800)

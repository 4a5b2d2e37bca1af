# ys_discover_tests(TARGET LABEL [SLOW Suite.Name ...]): gtest_discover_tests with the label LABEL
# on every test of TARGET, and the labels LABEL and `slow` on the tests named after SLOW. `slow`
# marks a test that takes over a minute under the sanitizers (scripts/test_sanitizers.sh leaves
# the label out); the release run keeps them all (README). The labels are set by a file CTest
# reads after the discovered tests; a SLOW name that no test has makes CTest report an error.
include(GoogleTest)
function(ys_discover_tests target label)
  cmake_parse_arguments(ARG "" "" "SLOW" ${ARGN})
  gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  if(NOT ARG_SLOW)
    return()
  endif()
  set(script "")
  foreach(name IN LISTS ARG_SLOW)
    string(APPEND script "set_tests_properties([=[${name}]=] PROPERTIES LABELS \"${label};slow\")\n")
  endforeach()
  set(file "${CMAKE_CURRENT_BINARY_DIR}/${target}_slow_labels.cmake")
  file(WRITE "${file}" "${script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${file}")
endfunction()

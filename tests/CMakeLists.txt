find_package(GTest REQUIRED)
include(GoogleTest)

# Engine unit and physics tests (fast; the default label).
add_executable(test_engine
  neighbor/test_neighbor_list.cpp
)
target_link_libraries(test_engine PRIVATE ys_engine GTest::gtest_main)
gtest_discover_tests(test_engine PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)

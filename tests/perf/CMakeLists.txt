# Threads inside one system (ShearSim::set_threads): bitwise the same trajectory for any thread
# count (label perf; fast).
add_executable(test_perf test_threads.cpp)
target_include_directories(test_perf PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(test_perf PRIVATE ys_engine GTest::gtest_main ys_warnings)
ys_discover_tests(test_perf perf)

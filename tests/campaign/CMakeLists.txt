# Campaign room tests (label campaign; the MPI one also label mpi). Tiny 2D trials, < 90 s total.
add_library(ys_campaign_test_util STATIC campaign_test_util.cpp)
target_link_libraries(ys_campaign_test_util PUBLIC ys_campaign PRIVATE ys_warnings)
target_compile_definitions(ys_campaign_test_util PRIVATE YS_EXE="$<TARGET_FILE:yieldscale>")

add_executable(test_campaign test_campaign_spec.cpp test_store.cpp test_store_dump.cpp test_store_union.cpp test_cost_model.cpp test_runs.cpp
  test_reliability.cpp test_reliability_imports.cpp)
target_link_libraries(test_campaign PRIVATE ys_campaign_test_util GTest::gtest_main ys_warnings)
target_compile_definitions(test_campaign PRIVATE YS_EXE="$<TARGET_FILE:yieldscale>")
add_dependencies(test_campaign yieldscale)
ys_discover_tests(test_campaign campaign)

if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_executable(test_campaign_mpi test_mpi.cpp)
  target_link_libraries(test_campaign_mpi PRIVATE ys_campaign_test_util GTest::gtest_main ys_warnings)
  target_compile_definitions(test_campaign_mpi PRIVATE YS_EXE="$<TARGET_FILE:yieldscale>"
                             YS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_campaign_mpi yieldscale)
  add_test(NAME campaign.mpi_matches_threads COMMAND test_campaign_mpi)
  set_tests_properties(campaign.mpi_matches_threads PROPERTIES LABELS "campaign;mpi" TIMEOUT 300)
endif()

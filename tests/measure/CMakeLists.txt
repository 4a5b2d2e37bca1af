# Measurement room and snapshot I/O (label measure).
add_executable(test_measure
  test_lattices.cpp
  test_ms_packing.cpp
  test_sheared_ms.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../io/test_snapshot.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../io/test_resume_snapshot.cpp)
target_include_directories(test_measure PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_measure PRIVATE ys_engine GTest::gtest_main ys_warnings)
ys_discover_tests(test_measure measure SLOW ShearedMs.FluxAndStressRatio2D ShearedMs.FluxAndStressRatio3D)

# Cross-check of forces and virial against LAMMPS (label lammps; skips if lmp is not on PATH).
add_executable(test_lammps_crosscheck ${CMAKE_CURRENT_SOURCE_DIR}/../io/test_lammps_crosscheck.cpp)
target_include_directories(test_lammps_crosscheck PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_lammps_crosscheck PRIVATE ys_engine GTest::gtest_main ys_warnings)
ys_discover_tests(test_lammps_crosscheck lammps)

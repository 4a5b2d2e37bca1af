find_package(GTest REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/ys_discover_tests.cmake)

# Engine unit and physics tests (fast; label engine).
add_executable(test_engine
  contact/test_linear_spring.cpp
  contact/test_engine_kernel.cpp
  neighbor/test_neighbor_list.cpp
  dynamics/test_energy.cpp
  protocol/test_trial.cpp
  protocol/test_riverbed.cpp
  protocol/test_checkpoint.cpp
  protocol/test_incremental.cpp
  geometry/test_place_sparse.cpp
  geometry/test_periodic_shear.cpp
)
target_link_libraries(test_engine PRIVATE ys_engine GTest::gtest_main)
# Over a minute each under ASan (measured 2026-12-16: 60-350 s; each has a 2D or shorter sibling
# that goes through the same code): label slow, left out of the sanitizer run only.
ys_discover_tests(test_engine engine SLOW PlaceSparse.GridEqualsBruteForce3D
  Incremental.OneStepToSigmaIsTheOneStepTrialBitwise
  Incremental.StepsEndMechanicallyStableAtTheFinalSigma
  Checkpoint.ShearStageResumesBitwise3D Trial.MsForceBalance3D)

add_test(NAME cli.bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:yieldscale>)
set_tests_properties(cli.bad_input PROPERTIES LABELS cli)
add_test(NAME cli.help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/help.sh $<TARGET_FILE:yieldscale>
  ${PROJECT_SOURCE_DIR}/docs/yieldscale.1 ${PROJECT_SOURCE_DIR}/docs/configuration.md)
set_tests_properties(cli.help PROPERTIES LABELS cli)

# Snapshots and trajectories of real trials read back by ASE (Debian's python3-ase; skipped if it
# is absent) and checked against OVITO's documented extended XYZ columns (always).
foreach(reader ovito ase)
  add_test(NAME io.extxyz_${reader} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/io/extxyz_readers.sh
    $<TARGET_FILE:yieldscale> ${reader})
  set_tests_properties(io.extxyz_${reader} PROPERTIES LABELS "measure;program" SKIP_RETURN_CODE 77)
endforeach()
# Logs and signals: progress in a log without '\r'; SIGINT / SIGTERM say what is stored, exit
# 130 / 143, and the same command resumes (about 15 s).
add_test(NAME cli.interrupt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt.sh $<TARGET_FILE:yieldscale>
  ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.interrupt PROPERTIES LABELS cli)
# Trajectory frames line up with the thermo rows; --from-snapshot refuses what is not MS.
add_test(NAME io.trajectory_fields COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/io/trajectory_fields.sh
  $<TARGET_FILE:yieldscale>)
set_tests_properties(io.trajectory_fields PROPERTIES LABELS "measure;program")
# analyze and report read campaign dumps directly (about 15 s: one is the committed 2D dump).
add_test(NAME cli.dump_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/dump_input.sh $<TARGET_FILE:yieldscale>
  ${PROJECT_SOURCE_DIR}/results/repro-2d/trials.jsonl.gz)
set_tests_properties(cli.dump_input PROPERTIES LABELS cli)
# examples/lammps/in.continue follows the engine from a written data file (label lammps; skipped
# without lmp; about 4 s).
add_test(NAME io.lammps_continue COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/io/lammps_continue.sh
  $<TARGET_FILE:yieldscale> ${PROJECT_SOURCE_DIR}/examples/lammps/in.continue)
set_tests_properties(io.lammps_continue PROPERTIES LABELS lammps SKIP_RETURN_CODE 77)
# campaign plan on the committed 2D dt_frac 0.1 study (about 15 s).
add_test(NAME cli.campaign_plan COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_plan.sh $<TARGET_FILE:yieldscale>
  ${PROJECT_SOURCE_DIR}/results/repro-2d-dt01)
set_tests_properties(cli.campaign_plan PROPERTIES LABELS cli)
add_test(NAME cli.reliability COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/reliability.sh $<TARGET_FILE:yieldscale>)
set_tests_properties(cli.reliability PROPERTIES LABELS cli)

foreach(room measure campaign analysis report perf)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt AND NOT room IN_LIST YS_SKIP_ROOMS)
    add_subdirectory(${room})
  endif()
endforeach()


# The rooms' include rules (ARCHITECTURE.md "Rooms"; scripts/check_rooms.py).
add_test(NAME rooms.includes COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_rooms.py
  ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(rooms.includes PROPERTIES LABELS build)

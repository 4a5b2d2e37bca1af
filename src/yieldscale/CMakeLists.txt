# version.hpp carries `git describe`, refreshed on every build (cmake/ys_version.cmake), not only
# when CMake configures: trials and campaign databases record it.
set(YS_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(YS_VERSION_HPP ${YS_GENERATED_INCLUDE}/yieldscale/version.hpp)
set(YS_VERSION_ARGS -DSRC_DIR=${PROJECT_SOURCE_DIR} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in
  -DOUT=${YS_VERSION_HPP} -DPROJECT_VERSION=${PROJECT_VERSION}
  -DPROJECT_SOURCE_DIR=${PROJECT_SOURCE_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} ${YS_VERSION_ARGS} -P
  ${PROJECT_SOURCE_DIR}/cmake/ys_version.cmake)
add_custom_target(ys_version
  COMMAND ${CMAKE_COMMAND} ${YS_VERSION_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/ys_version.cmake
  BYPRODUCTS ${YS_VERSION_HPP} VERBATIM)

# One library per room (ARCHITECTURE.md "Rooms"), linked along the allowed dependencies:
#   core, io -> neighbor -> contact; core -> dynamics; contact + dynamics + io -> measure;
#   dynamics + io -> geometry; geometry + measure -> protocol -> snapshot; core -> analysis;
#   protocol + analysis -> campaign; snapshot + campaign -> cli (the executable).
# scripts/check_rooms.py (test rooms.includes) fails when a room includes a header of a room it
# may not use. ys_engine is every engine room together (tests, benchmarks, the Python module).
function(ys_room name kind)
  add_library(ys_${name} ${kind} ${ARGN})
  if(kind STREQUAL "INTERFACE")
    target_include_directories(ys_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
  else()
    target_include_directories(ys_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(ys_${name} PRIVATE ys_warnings)
  endif()
endfunction()

# core: Vec, Box, System, RNG, the build's version string (the one file that sees version.hpp).
ys_room(core STATIC core/version.cpp)
add_dependencies(ys_core ys_version)
target_include_directories(ys_core PRIVATE ${YS_GENERATED_INCLUDE})
# Threads inside one large system (ShearSim::set_threads, bench/bulk_scaling); off by default.
# The pragmas are in contact/, dynamics/ and protocol/ headers, so every engine room compiles
# with OpenMP as before.
if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(ys_core PUBLIC OpenMP::OpenMP_CXX)
endif()
# io: the configuration (Params, key table, TOML, memory estimate, atomic files).
ys_room(io STATIC io/key_table.cpp io/atomic_file.cpp io/memory_estimate.cpp)
target_link_libraries(ys_io PUBLIC fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
ys_room(neighbor STATIC neighbor/cell_list.cpp)
target_link_libraries(ys_neighbor PUBLIC ys_core)
ys_room(contact STATIC contact/spring_law_batch.cpp)
target_link_libraries(ys_contact PUBLIC ys_neighbor)
ys_room(dynamics INTERFACE)
target_link_libraries(ys_dynamics INTERFACE ys_core)
ys_room(measure STATIC
  measure/contacts_rattlers.cpp
  measure/stress_fabric.cpp
  measure/packing_fraction.cpp
  measure/microstructure.cpp)
target_link_libraries(ys_measure PUBLIC ys_contact ys_dynamics ys_io)
ys_room(geometry STATIC geometry/grains.cpp geometry/simple_shear.cpp geometry/riverbed.cpp
        geometry/periodic_shear.cpp)
target_link_libraries(ys_geometry PUBLIC ys_dynamics ys_io)
ys_room(protocol STATIC protocol/trial.cpp protocol/checkpoint.cpp)
target_link_libraries(ys_protocol PUBLIC ys_geometry ys_measure)
# snapshot: extended XYZ and LAMMPS data of systems and packings, a trial's snapshot files.
ys_room(snapshot STATIC snapshot/extxyz.cpp snapshot/lammps_data.cpp snapshot/trial_files.cpp)
target_link_libraries(ys_snapshot PUBLIC ys_protocol)
add_library(ys_engine INTERFACE)
target_link_libraries(ys_engine INTERFACE ys_snapshot)

# Optional rooms with their own CMakeLists (each defines a library the executable links).
foreach(room campaign analysis)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt AND NOT room IN_LIST YS_SKIP_ROOMS)
    add_subdirectory(${room})
  endif()
endforeach()

# Every cli/*.cpp is part of the executable; subcommands register themselves.
file(GLOB YS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(yieldscale ${YS_CLI_SOURCES})
target_link_libraries(yieldscale PRIVATE ys_engine ys_warnings)
target_include_directories(yieldscale PRIVATE ${YS_GENERATED_INCLUDE})  # YS_PLOTS_DIR (report)
foreach(lib ys_campaign ys_analysis)
  if(TARGET ${lib})
    target_link_libraries(yieldscale PRIVATE ${lib})
  endif()
endforeach()
set_target_properties(yieldscale PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

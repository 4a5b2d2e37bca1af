# The engine library: core, contact, neighbor, dynamics, geometry, protocol, measure and io in one
# static library (ys_engine); the rooms are folders (ARCHITECTURE.md). campaign/ and analysis/
# are libraries of their own.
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

add_library(ys_engine STATIC
  contact/spring_law_batch.cpp
  neighbor/cell_list.cpp
  geometry/simple_shear.cpp
  geometry/riverbed.cpp
  protocol/trial.cpp
  protocol/checkpoint.cpp
  measure/contacts_rattlers.cpp
  measure/stress_fabric.cpp
  measure/packing_fraction.cpp
  measure/microstructure.cpp
  io/key_table.cpp
  io/atomic_file.cpp
  io/memory_estimate.cpp
  io/snapshot_extxyz.cpp
  io/snapshot_lammps.cpp
)
add_library(ys_measure ALIAS ys_engine)
add_dependencies(ys_engine ys_version)
target_include_directories(ys_engine PUBLIC ${PROJECT_SOURCE_DIR}/src ${YS_GENERATED_INCLUDE})
target_link_libraries(ys_engine PUBLIC fmt::fmt nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus PRIVATE ys_warnings)
# Threads inside one large system (ShearSim::set_threads, bench/bulk_scaling); off by default.
if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(ys_engine PUBLIC OpenMP::OpenMP_CXX)
endif()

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
foreach(lib ys_campaign ys_analysis)
  if(TARGET ${lib})
    target_link_libraries(yieldscale PRIVATE ${lib})
  endif()
endforeach()
set_target_properties(yieldscale PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

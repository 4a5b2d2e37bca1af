# The yieldscale library: one static library per data-flow room would be overkill at this size;
# the engine is one library (ys_engine) and the rooms are folders. See ARCHITECTURE.md.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/yieldscale/version.hpp @ONLY)

add_library(ys_engine STATIC
  neighbor/cell_list.cpp
  geometry/simple_shear.cpp
  protocol/trial.cpp
  io/key_table.cpp
)
target_include_directories(ys_engine PUBLIC ${PROJECT_SOURCE_DIR}/src
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ys_engine PUBLIC fmt::fmt nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus PRIVATE ys_warnings)

add_executable(yieldscale cli/main.cpp cli/key_args.cpp cli/trial_command.cpp)
target_link_libraries(yieldscale PRIVATE ys_engine ys_warnings)
set_target_properties(yieldscale PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

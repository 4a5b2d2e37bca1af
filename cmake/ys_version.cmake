# Writes OUT from the template IN with YS_GIT_DESCRIBE = `git describe` of SRC_DIR at build time
# (src/yieldscale/CMakeLists.txt runs it on every build, target ys_version). configure_file leaves
# OUT untouched when the text is unchanged, so an unchanged version rebuilds nothing, and a new
# commit or an edit (-dirty) reaches the version that trials and campaign databases record.
#   cmake -DSRC_DIR=... -DIN=... -DOUT=... -DPROJECT_VERSION=... -DPROJECT_SOURCE_DIR=... -P ys_version.cmake
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${SRC_DIR} OUTPUT_VARIABLE YS_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT YS_GIT_DESCRIBE)
  set(YS_GIT_DESCRIBE "unknown")
endif()
configure_file(${IN} ${OUT} @ONLY)

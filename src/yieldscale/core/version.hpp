// The build, as trials, checkpoints, campaign databases and analysis.json record it:
// "yieldscale <version> (<git describe>)". Compiled once (core/version.cpp) from the build-time
// header version.hpp, so a new commit recompiles one file.
#pragma once
#include <string>

namespace ys {

std::string version_string();

}  // namespace ys

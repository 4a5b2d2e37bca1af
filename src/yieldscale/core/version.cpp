#include "yieldscale/core/version.hpp"

#include "yieldscale/version.hpp"  // generated at build time (src/yieldscale/CMakeLists.txt)

namespace ys {

std::string version_string() {
  return std::string("yieldscale ") + YS_VERSION + " (" + YS_GIT + ")";
}

}  // namespace ys

// Shared helpers of the snapshot writers (snapshot/extxyz, snapshot/lammps_data).
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::snapshot::detail {

// The shortest text that reads back (strtod) as the same double: 0.7, not 0.69999999999999996.
inline std::string real(double x) { return fmt::format("{}", x); }

// Writes text to path through io::AtomicFile (whole or not at all), or appends it to path (a
// trajectory's next frame: the file grows by whole frames, so a killed run leaves the frames it
// finished); throws io::ConfigError.
inline void write_text(const std::string& path, const std::string& text, bool append = false) {
  if (!append) {
    io::AtomicFile out(path);
    out.stream() << text;
    out.commit();
    return;
  }
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw io::ConfigError(fmt::format("cannot open '{}' for writing", path));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw io::ConfigError(fmt::format("error writing '{}'", path));
}

}  // namespace ys::snapshot::detail

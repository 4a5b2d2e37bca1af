#include "yieldscale/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <fmt/format.h>

#include "yieldscale/io/key_table.hpp"

namespace ys::io {
namespace fs = std::filesystem;

void check_output_file(const std::string& path, const std::string& what) {
  if (path.empty()) throw ConfigError(fmt::format("{}: empty file name", what));
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec) && !fs::is_regular_file(path, ec))
    return;  // a device or pipe (/dev/stdout): written in place
  if (fs::is_directory(path))
    throw ConfigError(fmt::format("{}: '{}' is a directory, not a file", what, path));
  const fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  if (!fs::is_directory(dir))
    throw ConfigError(
        fmt::format("{}: cannot write '{}': the directory '{}' does not exist", what, path, dir));
  if (::access(dir.c_str(), W_OK) != 0)
    throw ConfigError(
        fmt::format("{}: cannot write '{}': the directory '{}' is not writable", what, path, dir));
}

void refuse_output_onto_input(const std::string& output, const std::vector<std::string>& inputs,
                              const std::string& what) {
  std::error_code ec;
  for (const auto& in : inputs) {
    if (in.empty()) continue;
    const bool same = fs::exists(output, ec) && fs::exists(in, ec)
                          ? fs::equivalent(output, in, ec)
                          : fs::weakly_canonical(output, ec) == fs::weakly_canonical(in, ec);
    if (same)
      throw ConfigError(
          fmt::format("{}: '{}' is the input '{}'; refusing to overwrite an input "
                      "with an output (choose another file)",
                      what, output, in));
  }
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (fs::exists(path_, ec) && !fs::is_regular_file(path_, ec)) {
    // A device or pipe (/dev/stdout, a FIFO): written in place, there is nothing to replace.
    out_.open(path_, std::ios::binary);
    if (!out_) throw ConfigError(fmt::format("cannot write '{}'", path_));
    return;
  }
  check_output_file(path_, "output");
  tmp_ = fmt::format("{}.tmp-{}", path_, getpid());
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw ConfigError(fmt::format("cannot write '{}' (temporary '{}')", path_, tmp_));
}

AtomicFile::~AtomicFile() {
  if (!done_) {
    out_.close();
    if (!tmp_.empty()) std::remove(tmp_.c_str());
  }
}

namespace {

// fsync of a closed file through a fresh descriptor (Linux reports a failed writeback of the
// file's pages on any descriptor opened later); "" or the error.
std::string sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  return rc == 0 || err == EINVAL || err == EROFS ? "" : std::strerror(err);
}

// Why a stream's write failed, as far as the file system tells: a full disk, or "write error".
std::string write_failure(const std::string& path) {
  struct statvfs fs {};
  const fs::path dir = fs::path(path).parent_path();
  if (::statvfs(dir.empty() ? "." : dir.c_str(), &fs) == 0 && (fs.f_bavail == 0 || fs.f_bfree == 0))
    return std::strerror(ENOSPC);
  return "write error";
}

}  // namespace

void AtomicFile::finish() {
  if (finished_ || done_) return;
  finished_ = true;
  out_.flush();
  if (tmp_.empty()) {  // in place
    if (!out_) {
      done_ = true;
      throw std::runtime_error(fmt::format("writing '{}' failed", path_));
    }
    return;
  }
  const bool ok = static_cast<bool>(out_);
  out_.close();  // writes what the buffer still holds: ENOSPC may show only here
  const std::string why = !ok || !out_ ? write_failure(tmp_) : sync_file(tmp_);
  if (!why.empty()) {
    std::remove(tmp_.c_str());
    done_ = true;
    throw std::runtime_error(
        fmt::format("writing '{}' failed ({}; disk full?); it was not changed", path_, why));
  }
}

void AtomicFile::commit() {
  finish();
  if (done_) return;  // in place
  if (tmp_.empty()) {
    done_ = true;
    return;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp_.c_str());
    done_ = true;
    throw std::runtime_error(
        fmt::format("cannot rename the finished output onto '{}' ({})", path_, why));
  }
  done_ = true;
}

}  // namespace ys::io

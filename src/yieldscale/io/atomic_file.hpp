// Output files that appear whole or not at all: written to a temporary file beside the target
// (same directory, so the rename cannot cross file systems) and renamed over it only by commit();
// an error or an exception before that leaves the target as it was and removes the temporary.
// The temporary is flushed, closed and fsync'ed with every step checked before the rename, so a
// full disk (ENOSPC, at a write, the close or the fsync) is an error, never a truncated output.
// Several files that belong together (an analysis directory) call finish() on each before
// commit() on any: a failure then leaves all the old files.
// Every output the CLI writes whole goes through it (trial --output, snapshots, campaign export
// -o, the analysis files of analyze and report); a trial's --thermo series and a trajectory are
// streams, written as the run goes. A target that exists and is not a regular file
// (/dev/stdout, a FIFO) is written in place.
#pragma once
#include <fstream>
#include <string>
#include <vector>

namespace ys::io {

class AtomicFile {
 public:
  // Throws ConfigError when the directory of `path` does not exist or is not writable, or when
  // `path` is a directory.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // without commit(): removes the temporary, the target is untouched
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, closes and fsyncs the temporary, checking each step (std::runtime_error naming the
  // target on failure; the temporary is removed, the target untouched). Idempotent.
  void finish();
  // finish(), then renames over the target (std::runtime_error on failure).
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool finished_ = false;
  bool done_ = false;
};

// Checks, before any work, that `path` can become an output file: its directory exists and is
// writable and it is not a directory (ConfigError naming `what`, e.g. "--output", otherwise).
void check_output_file(const std::string& path, const std::string& what);

// Refuses (ConfigError) an output path that is one of the inputs (the same file, whatever the
// spelling), so an output never overwrites what it is made from.
void refuse_output_onto_input(const std::string& output, const std::vector<std::string>& inputs,
                              const std::string& what);

}  // namespace ys::io

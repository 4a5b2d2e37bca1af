// Helpers of the campaign tests: temporary directories, campaign files, running the executable
// (fork/exec, so a run can be killed), and the rows of a database in comparable form.
#pragma once
#include <string>
#include <vector>

#include <sys/types.h>

namespace ys::campaign::test {

struct TempDir {
  TempDir();
  ~TempDir();
  std::string path;
  std::string operator/(const std::string& name) const { return path + "/" + name; }
};

void write_file(const std::string& path, const std::string& text);
std::string read_file(const std::string& path);  // bytes; "" if absent

// A small fast 2D campaign: f_tol 1e-4, gamma_max 1 (each trial well under a second).
std::string campaign_toml(const std::string& L, const std::string& sigma, int trials,
                          const std::string& extra = "");

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};
// Runs argv[0] = program with args; stdout/stderr captured. Extra env entries "K=V".
RunResult run_program(const std::string& program, const std::vector<std::string>& args,
                      const std::vector<std::string>& env = {});
RunResult yieldscale(const std::vector<std::string>& args);
// Starts yieldscale without waiting (stderr to a file); returns the pid.
pid_t spawn_yieldscale(const std::vector<std::string>& args, const std::string& err_file);

// Every trial row ordered by (L, sigma, trial), as text: all columns except the wall-time ones
// (prep_wall_s, shear_wall_s, wall_s, finished_at); the result JSON without its "wall_s" keys.
std::vector<std::string> comparable_rows(const std::string& db_path);
long count_trials(const std::string& db_path);    // 0 if the table is not there yet
long ran_trials(const std::string& stderr_text);  // from the "ran N trials" summary, -1 if none

}  // namespace ys::campaign::test

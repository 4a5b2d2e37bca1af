#include "campaign_test_util.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "yieldscale/campaign/sqlite_db.hpp"

namespace ys::campaign::test {
namespace {

void strip_wall(nlohmann::json& j) {
  if (!j.is_object()) return;
  j.erase("wall_s");
  for (auto& [k, v] : j.items()) strip_wall(v);
}

[[noreturn]] void exec_child(const std::string& program, const std::vector<std::string>& args,
                             const std::vector<std::string>& env) {
  for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(program.c_str(), argv.data());
  _exit(127);
}

void redirect(int fd, const std::string& file) {
  const int f = open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  dup2(f, fd);
  close(f);
}

}  // namespace

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "ys-campaign-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path = tmpl;
}
TempDir::~TempDir() { std::filesystem::remove_all(path); }

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string campaign_toml(const std::string& L, const std::string& sigma, int trials,
                          const std::string& extra) {
  return fmt::format(
      "dim = 2\nL = {}\nsigma = {}\ntrials = {}\nseed = 7\nf_tol = 1e-4\n"
      "gamma_max = 1.0\n{}",
      L, sigma, trials, extra);
}

RunResult run_program(const std::string& program, const std::vector<std::string>& args,
                      const std::vector<std::string>& env) {
  const TempDir tmp;
  const pid_t pid = fork();
  if (pid == 0) {
    redirect(1, tmp / "out");
    redirect(2, tmp / "err");
    exec_child(program, args, env);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), read_file(tmp / "out"),
          read_file(tmp / "err")};
}

RunResult yieldscale(const std::vector<std::string>& args) { return run_program(YS_EXE, args); }

pid_t spawn_yieldscale(const std::vector<std::string>& args, const std::string& err_file) {
  const pid_t pid = fork();
  if (pid == 0) {
    redirect(1, err_file + ".out");
    redirect(2, err_file);
    exec_child(YS_EXE, args, {});
  }
  return pid;
}

std::vector<std::string> comparable_rows(const std::string& db_path) {
  const Db db(db_path, Db::Mode::read_only);
  Stmt q(db, "SELECT * FROM trials ORDER BY L, sigma, trial");
  std::vector<std::string> rows;
  while (q.step()) {
    std::string row;
    for (int c = 0; c < q.column_count(); ++c) {
      const std::string name = q.column_name(c);
      if (name == "prep_wall_s" || name == "shear_wall_s" || name == "wall_s" ||
          name == "finished_at")
        continue;
      std::string v;
      switch (q.column_type(c)) {
        case Stmt::Type::null:
          v = "NULL";
          break;
        case Stmt::Type::integer:
          v = std::to_string(q.column_int(c));
          break;
        case Stmt::Type::real:
          v = fmt::format("{}", q.column_double(c));
          break;
        default:
          v = q.column_text(c);
      }
      if (name == "result") {
        auto j = nlohmann::json::parse(v);
        strip_wall(j);
        v = j.dump();
      }
      row += name + "=" + v + " ";
    }
    rows.push_back(row);
  }
  return rows;
}

long count_trials(const std::string& db_path) {
  if (!std::filesystem::exists(db_path)) return 0;
  try {
    const Db db(db_path, Db::Mode::read_only);
    Stmt q(db, "SELECT COUNT(*) FROM trials");
    return q.step() ? q.column_int(0) : 0;
  } catch (const std::exception&) {
    return 0;  // being created
  }
}

long ran_trials(const std::string& err) {
  std::smatch m;
  return std::regex_search(err, m, std::regex("ran (\\d+) trials")) ? std::stol(m[1]) : -1;
}

}  // namespace ys::campaign::test

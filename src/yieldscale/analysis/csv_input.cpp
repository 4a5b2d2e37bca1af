#include "yieldscale/analysis/csv_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <tuple>

namespace ys::analysis {

namespace {

const std::vector<std::string> kRequired{"dim", "L", "sigma", "gamma_ms", "censored"};
const std::vector<std::string> kOptional{"geometry", "trial"};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::optional<long> to_int(const std::string& s) {
  long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> to_real(const std::string& s) {
  if (s.empty()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size()) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::vector<TrialRecord> read_trials_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw CsvError(path + ": cannot read the CSV file");
  std::string line;
  int line_no = 0;
  std::map<std::string, std::size_t> col;
  std::size_t n_cols = 0;
  std::vector<TrialRecord> out;
  std::map<std::tuple<std::string, int, int, double>, int> next_trial;
  while (std::getline(f, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> fields = split(t);
    const std::string where = fmt::format("{}:{}", path, line_no);
    if (col.empty()) {  // the header
      for (std::size_t k = 0; k < fields.size(); ++k) {
        const std::string& name = fields[k];
        const bool known = std::find(kRequired.begin(), kRequired.end(), name) != kRequired.end() ||
                           std::find(kOptional.begin(), kOptional.end(), name) != kOptional.end();
        if (!known) {
          throw CsvError(fmt::format("{}: unknown column '{}' (columns: {}; optional: {})", where,
                                     name, join(kRequired), join(kOptional)));
        }
        if (col.count(name))
          throw CsvError(fmt::format("{}: column '{}' appears twice", where, name));
        col[name] = k;
      }
      for (const auto& name : kRequired) {
        if (!col.count(name)) {
          throw CsvError(fmt::format("{}: the header lacks column '{}' (required: {})", where, name,
                                     join(kRequired)));
        }
      }
      n_cols = fields.size();
      continue;
    }
    if (fields.size() != n_cols) {
      throw CsvError(
          fmt::format("{}: {} fields, the header has {} columns", where, fields.size(), n_cols));
    }
    auto bad = [&](const std::string& name, const std::string& what) {
      return CsvError(fmt::format("{}: column '{}' = '{}' is not allowed (allowed: {})", where,
                                  name, fields[col.at(name)], what));
    };
    TrialRecord r;
    const auto dim = to_int(fields[col.at("dim")]);
    if (!dim || (*dim != 2 && *dim != 3)) throw bad("dim", "2 or 3");
    r.dim = static_cast<int>(*dim);
    const auto L = to_int(fields[col.at("L")]);
    if (!L || *L < 2 || *L > 1000000) throw bad("L", "integer, 2 <= L <= 1000000");
    r.L = static_cast<int>(*L);
    const auto sigma = to_real(fields[col.at("sigma")]);
    if (!sigma || !std::isfinite(*sigma) || *sigma < 0.0) throw bad("sigma", "finite real >= 0");
    r.sigma = *sigma;
    // An MS trial's strain may be slightly negative (a plate that settled backwards; the
    // campaign store keeps such trials), a censored trial's is where it was stopped, >= 0.
    const auto g = to_real(fields[col.at("gamma_ms")]);
    if (!g || !std::isfinite(*g)) throw bad("gamma_ms", "finite real (>= 0 when censored)");
    r.gamma = *g;
    const std::string& c = fields[col.at("censored")];
    if (c == "1" || c == "true" || c == "True" || c == "TRUE") {
      if (*g < 0.0) throw bad("gamma_ms", "finite real (>= 0 when censored)");
      r.status = TrialStatus::censored;
    } else if (c == "0" || c == "false" || c == "False" || c == "FALSE") {
      r.status = TrialStatus::ms;
    } else {
      throw bad("censored", "0, 1, false or true");
    }
    if (col.count("geometry")) {
      r.geometry = fields[col.at("geometry")];
      if (r.geometry != "shear" && r.geometry != "riverbed")
        throw bad("geometry", "shear or riverbed");
    }
    int& next = next_trial[{r.geometry, r.dim, r.L, r.sigma}];
    if (col.count("trial")) {
      const auto tr = to_int(fields[col.at("trial")]);
      if (!tr || *tr < 0) throw bad("trial", "integer >= 0");
      r.trial = static_cast<int>(*tr);
    } else {
      r.trial = next;
    }
    ++next;
    out.push_back(std::move(r));
  }
  if (col.empty())
    throw CsvError(path + ": no header row (required columns: " + join(kRequired) + ")");
  if (out.empty()) throw CsvError(path + ": the CSV file holds no trials (only a header)");
  return out;
}

}  // namespace ys::analysis

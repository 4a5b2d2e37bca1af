#include "yieldscale/analysis/csv_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <tuple>

namespace ys::analysis {

namespace {

const std::vector<std::string> kRequired{"dim", "L", "sigma", "gamma_ms", "censored"};
const std::vector<std::string> kOptional{"geometry", "trial", "status"};

std::string_view trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// One line split at commas; a field in double quotes may hold commas and "" for a quote (what
// `campaign export --format csv` and pandas write). Fields are trimmed. false: an unclosed quote.
bool split(std::string_view line, std::vector<std::string>& out) {
  out.clear();
  std::string field;
  std::size_t i = 0;
  for (;;) {
    field.clear();
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i < line.size() && line[i] == '"') {
      ++i;
      for (;;) {
        if (i >= line.size()) return false;
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field.push_back('"');
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        field.push_back(line[i++]);
      }
      const auto comma = line.find(',', i);
      i = comma == std::string_view::npos ? line.size() : comma;
      out.push_back(field);
    } else {
      const auto comma = line.find(',', i);
      const auto end = comma == std::string_view::npos ? line.size() : comma;
      out.emplace_back(trim(line.substr(i, end - i)));
      i = end;
    }
    if (i >= line.size()) return true;
    ++i;  // the comma
  }
}

std::string join(const std::vector<std::string>& v, std::size_t max = 1000) {
  std::string s;
  for (std::size_t k = 0; k < v.size() && k < max; ++k) s += (s.empty() ? "" : ", ") + v[k];
  if (v.size() > max) s += fmt::format(", ... ({} in all)", v.size());
  return s;
}

// A value as a message shows it: whole up to 60 characters, else its start and its length (a
// 10 MB field is never echoed whole).
std::string shown(std::string_view v) {
  if (v.size() <= 60) return std::string(v);
  return fmt::format("{}... ({} characters)", v.substr(0, 40), v.size());
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t here = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = here;
    }
  }
  return d[b.size()];
}

std::optional<long> to_int(std::string_view s) {
  long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> to_real(std::string_view s) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

}  // namespace

std::vector<TrialRecord> read_trials_csv(const std::string& path, std::ostream& notes) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CsvError(path + ": cannot read the CSV file");
  std::string line;
  int line_no = 0;
  bool have_header = false;
  std::size_t n_cols = 0;
  // Column index of each known name (kNone: absent).
  std::size_t c_dim = kNone, c_L = kNone, c_sigma = kNone, c_gamma = kNone, c_cens = kNone,
              c_geom = kNone, c_trial = kNone, c_status = kNone;
  std::vector<TrialRecord> out;
  std::map<std::tuple<std::string, int, int, double>, int> next_trial;
  // (geometry, dim, L, sigma, trial) -> the line that gave it: a trial given twice is an error.
  std::map<std::tuple<std::string, int, int, double, int>, int> seen;
  std::vector<std::string> fields;
  std::vector<std::string> header;
  while (std::getline(f, line)) {
    ++line_no;
    std::string_view t = line;
    if (line_no == 1 && t.substr(0, 3) == "\xEF\xBB\xBF") t.remove_prefix(3);  // UTF-8 BOM
    t = trim(t);
    if (t.empty() || t[0] == '#') continue;
    auto where = [&] { return fmt::format("{}:{}", path, line_no); };
    if (!split(t, fields))
      throw CsvError(
          fmt::format("{}: a quoted field is not closed (no quoted line breaks)", where()));
    if (!have_header) {
      have_header = true;
      header = fields;
      std::vector<std::string> ignored;
      for (std::size_t k = 0; k < fields.size(); ++k) {
        const std::string& name = fields[k];
        std::size_t* slot = name == "dim"        ? &c_dim
                            : name == "L"        ? &c_L
                            : name == "sigma"    ? &c_sigma
                            : name == "gamma_ms" ? &c_gamma
                            : name == "censored" ? &c_cens
                            : name == "geometry" ? &c_geom
                            : name == "trial"    ? &c_trial
                            : name == "status"   ? &c_status
                                                 : nullptr;
        if (!slot) {
          ignored.push_back(shown(name.empty() ? "(empty name)" : name));
          continue;
        }
        if (*slot != kNone)
          throw CsvError(fmt::format("{}: column '{}' appears twice", where(), name));
        *slot = k;
      }
      const std::pair<const char*, std::size_t> required[] = {{"dim", c_dim},
                                                              {"L", c_L},
                                                              {"sigma", c_sigma},
                                                              {"gamma_ms", c_gamma},
                                                              {"censored", c_cens}};
      for (const auto& [name, c] : required) {
        if (c != kNone) continue;
        std::string hint;
        for (const auto& other : ignored)
          if (edit_distance(other, name) <= 2)
            hint = fmt::format("; did you mean '{}' for '{}'?", name, other);
        throw CsvError(fmt::format("{}: the header lacks column '{}' (required: {}){}", where(),
                                   name, join(kRequired), hint));
      }
      if (!ignored.empty())
        notes << fmt::format(
            "note: {}: ignoring {} column{} that the analysis does not use: {} (it reads {}; "
            "optional: {})\n",
            path, ignored.size(), ignored.size() == 1 ? "" : "s", join(ignored, 30),
            join(kRequired), join(kOptional));
      n_cols = fields.size();
      continue;
    }
    if (fields.size() != n_cols) {
      throw CsvError(
          fmt::format("{}: {} fields, the header has {} columns", where(), fields.size(), n_cols));
    }
    auto bad = [&](std::size_t c, const std::string& what) {
      return CsvError(fmt::format("{}: column '{}' = '{}' is not allowed (allowed: {})", where(),
                                  header[c], shown(fields[c]), what));
    };
    TrialRecord r;
    const auto dim = to_int(fields[c_dim]);
    if (!dim || (*dim != 2 && *dim != 3)) throw bad(c_dim, "2 or 3");
    r.dim = static_cast<int>(*dim);
    const auto L = to_int(fields[c_L]);
    if (!L || *L < 2 || *L > 1000000) throw bad(c_L, "integer, 2 <= L <= 1000000");
    r.L = static_cast<int>(*L);
    const auto sigma = to_real(fields[c_sigma]);
    if (!sigma || !std::isfinite(*sigma) || *sigma < 0.0) throw bad(c_sigma, "finite real >= 0");
    r.sigma = *sigma;
    const std::string& c = fields[c_cens];
    bool censored = false;
    if (c == "1" || c == "true" || c == "True" || c == "TRUE") {
      censored = true;
    } else if (c == "0" || c == "false" || c == "False" || c == "FALSE") {
      censored = false;
    } else {
      throw bad(c_cens, "0, 1, false or true");
    }
    r.status = censored ? TrialStatus::censored : TrialStatus::ms;
    if (c_status != kNone) {  // the export's column: failed trials are counted, not fitted
      const std::string& s = fields[c_status];
      if (s == "failed") r.status = TrialStatus::failed;
      else if (s != "ms" && s != "censored") throw bad(c_status, "ms, censored or failed");
      else if ((s == "censored") != censored)
        throw bad(c_status, fmt::format("'{}', as column 'censored' = '{}' says",
                                        censored ? "censored" : "ms", c));
    }
    // An MS trial's strain may be slightly negative (a plate that settled backwards; the
    // campaign store keeps such trials), a censored trial's is where it was stopped, >= 0.
    if (r.status == TrialStatus::failed) {
      r.gamma = to_real(fields[c_gamma]).value_or(std::nan(""));
    } else {
      const auto g = to_real(fields[c_gamma]);
      if (!g || !std::isfinite(*g) || (censored && *g < 0.0))
        throw bad(c_gamma, "finite real (>= 0 when censored)");
      r.gamma = *g;
    }
    if (c_geom != kNone) {
      r.geometry = fields[c_geom];
      if (r.geometry != "shear" && r.geometry != "riverbed" && r.geometry != "periodic_shear")
        throw bad(c_geom, "shear, riverbed or periodic_shear");
    }
    int& next = next_trial[{r.geometry, r.dim, r.L, r.sigma}];
    if (c_trial != kNone) {
      const auto tr = to_int(fields[c_trial]);
      if (!tr || *tr < 0 || *tr > 2000000000) throw bad(c_trial, "integer, 0 <= trial <= 2e9");
      r.trial = static_cast<int>(*tr);
      const auto [it, fresh] =
          seen.emplace(std::tuple{r.geometry, r.dim, r.L, r.sigma, r.trial}, line_no);
      if (!fresh)
        throw CsvError(fmt::format(
            "{}: trial ({}, dim {}, L {}, sigma {}, trial {}) is given twice: on line {} and on "
            "line {} (each trial once; merge or renumber the rows)",
            path, r.geometry, r.dim, r.L, shown(fields[c_sigma]), r.trial, it->second, line_no));
    } else {
      r.trial = next;
    }
    ++next;
    out.push_back(std::move(r));
  }
  if (!have_header)
    throw CsvError(path + ": no header row (required columns: " + join(kRequired) + ")");
  if (out.empty()) throw CsvError(path + ": the CSV file holds no trials (only a header)");
  return out;
}

std::vector<TrialRecord> read_trials_csv(const std::string& path) {
  return read_trials_csv(path, std::cerr);
}

}  // namespace ys::analysis

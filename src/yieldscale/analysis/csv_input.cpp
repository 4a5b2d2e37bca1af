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

// The column index of each known name (kNone: absent), the header and its width.
struct Columns {
  std::size_t dim = kNone, L = kNone, sigma = kNone, gamma = kNone, cens = kNone, geom = kNone,
              trial = kNone, status = kNone;
  std::vector<std::string> header;
  std::size_t n = 0;
};

std::size_t* column_slot(Columns& c, const std::string& name) {
  return name == "dim"        ? &c.dim
         : name == "L"        ? &c.L
         : name == "sigma"    ? &c.sigma
         : name == "gamma_ms" ? &c.gamma
         : name == "censored" ? &c.cens
         : name == "geometry" ? &c.geom
         : name == "trial"    ? &c.trial
         : name == "status"   ? &c.status
                              : nullptr;
}

Columns read_header(const std::vector<std::string>& fields, const std::string& where,
                    const std::string& path, std::ostream& notes) {
  Columns c;
  c.header = fields;
  std::vector<std::string> ignored;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const std::string& name = fields[k];
    std::size_t* slot = column_slot(c, name);
    if (!slot) {
      ignored.push_back(shown(name.empty() ? "(empty name)" : name));
      continue;
    }
    if (*slot != kNone) throw CsvError(fmt::format("{}: column '{}' appears twice", where, name));
    *slot = k;
  }
  const std::pair<const char*, std::size_t> required[] = {
      {"dim", c.dim}, {"L", c.L}, {"sigma", c.sigma}, {"gamma_ms", c.gamma}, {"censored", c.cens}};
  for (const auto& [name, col] : required) {
    if (col != kNone) continue;
    std::string hint;
    for (const auto& other : ignored)
      if (edit_distance(other, name) <= 2)
        hint = fmt::format("; did you mean '{}' for '{}'?", name, other);
    throw CsvError(fmt::format("{}: the header lacks column '{}' (required: {}){}", where, name,
                               join(kRequired), hint));
  }
  if (!ignored.empty())
    notes << fmt::format(
        "note: {}: ignoring {} column{} that the analysis does not use: {} (it reads {}; "
        "optional: {})\n",
        path, ignored.size(), ignored.size() == 1 ? "" : "s", join(ignored, 30), join(kRequired),
        join(kOptional));
  c.n = fields.size();
  return c;
}

// One data row's fields, for the checks.
struct Row {
  const std::vector<std::string>& fields;
  const Columns& c;
  const std::string& path;
  int line_no = 0;

  std::string where() const { return fmt::format("{}:{}", path, line_no); }
  CsvError bad(std::size_t col, const std::string& what) const {
    return CsvError(fmt::format("{}: column '{}' = '{}' is not allowed (allowed: {})", where(),
                                c.header[col], shown(fields[col]), what));
  }
};

// The row's status from `censored` and `status`; the export's failed trials are counted, not
// fitted.
TrialStatus row_status(const Row& row) {
  const std::string& c = row.fields[row.c.cens];
  bool censored = false;
  if (c == "1" || c == "true" || c == "True" || c == "TRUE") {
    censored = true;
  } else if (c == "0" || c == "false" || c == "False" || c == "FALSE") {
    censored = false;
  } else {
    throw row.bad(row.c.cens, "0, 1, false or true");
  }
  TrialStatus status = censored ? TrialStatus::censored : TrialStatus::ms;
  if (row.c.status != kNone) {
    const std::string& s = row.fields[row.c.status];
    if (s == "failed") status = TrialStatus::failed;
    else if (s != "ms" && s != "censored") throw row.bad(row.c.status, "ms, censored or failed");
    else if ((s == "censored") != censored)
      throw row.bad(row.c.status, fmt::format("'{}', as column 'censored' = '{}' says",
                                              censored ? "censored" : "ms", c));
  }
  return status;
}

// Every field of a data row but the trial index.
TrialRecord read_row(const Row& row) {
  const auto& fields = row.fields;
  const Columns& c = row.c;
  TrialRecord r;
  const auto dim = to_int(fields[c.dim]);
  if (!dim || (*dim != 2 && *dim != 3)) throw row.bad(c.dim, "2 or 3");
  r.dim = static_cast<int>(*dim);
  const auto L = to_int(fields[c.L]);
  if (!L || *L < 2 || *L > 1000000) throw row.bad(c.L, "integer, 2 <= L <= 1000000");
  r.L = static_cast<int>(*L);
  const auto sigma = to_real(fields[c.sigma]);
  if (!sigma || !std::isfinite(*sigma) || *sigma < 0.0) throw row.bad(c.sigma, "finite real >= 0");
  r.sigma = *sigma;
  r.status = row_status(row);
  // An MS trial's strain may be slightly negative (a plate that settled backwards; the
  // campaign store keeps such trials), a censored trial's is where it was stopped, >= 0.
  if (r.status == TrialStatus::failed) {
    r.strain = to_real(fields[c.gamma]).value_or(std::nan(""));
  } else {
    const auto g = to_real(fields[c.gamma]);
    if (!g || !std::isfinite(*g) || (r.status == TrialStatus::censored && *g < 0.0))
      throw row.bad(c.gamma, "finite real (>= 0 when censored)");
    r.strain = *g;
  }
  if (c.geom != kNone) {
    r.geometry = fields[c.geom];
    if (r.geometry != "shear" && r.geometry != "riverbed" && r.geometry != "periodic_shear")
      throw row.bad(c.geom, "shear, riverbed or periodic_shear");
  }
  return r;
}

// The trial indices: the `trial` column (each trial once), else the row order within the point.
struct TrialNumbers {
  std::map<std::tuple<std::string, int, int, double>, int> next;
  // (geometry, dim, L, sigma, trial) -> the line that gave it: a trial given twice is an error.
  std::map<std::tuple<std::string, int, int, double, int>, int> seen;

  void assign(TrialRecord& r, const Row& row) {
    int& n = next[{r.geometry, r.dim, r.L, r.sigma}];
    if (row.c.trial != kNone) {
      const auto tr = to_int(row.fields[row.c.trial]);
      if (!tr || *tr < 0 || *tr > 2000000000)
        throw row.bad(row.c.trial, "integer, 0 <= trial <= 2e9");
      r.trial = static_cast<int>(*tr);
      const auto [it, fresh] =
          seen.emplace(std::tuple{r.geometry, r.dim, r.L, r.sigma, r.trial}, row.line_no);
      if (!fresh)
        throw CsvError(fmt::format(
            "{}: trial ({}, dim {}, L {}, sigma {}, trial {}) is given twice: on line {} and on "
            "line {} (each trial once; merge or renumber the rows)",
            row.path, r.geometry, r.dim, r.L, shown(row.fields[row.c.sigma]), r.trial, it->second,
            row.line_no));
    } else {
      r.trial = n;
    }
    ++n;
  }
};

}  // namespace

std::vector<TrialRecord> read_trials_csv(const std::string& path, std::ostream& notes) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CsvError(path + ": cannot read the CSV file");
  std::string line;
  int line_no = 0;
  std::optional<Columns> cols;
  std::vector<TrialRecord> out;
  TrialNumbers numbers;
  std::vector<std::string> fields;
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
    if (!cols) {
      cols = read_header(fields, where(), path, notes);
      continue;
    }
    if (fields.size() != cols->n) {
      throw CsvError(
          fmt::format("{}: {} fields, the header has {} columns", where(), fields.size(), cols->n));
    }
    const Row row{fields, *cols, path, line_no};
    TrialRecord r = read_row(row);
    numbers.assign(r, row);
    out.push_back(std::move(r));
  }
  if (!cols) throw CsvError(path + ": no header row (required columns: " + join(kRequired) + ")");
  if (out.empty()) throw CsvError(path + ": the CSV file holds no trials (only a header)");
  return out;
}

std::vector<TrialRecord> read_trials_csv(const std::string& path) {
  return read_trials_csv(path, std::cerr);
}

}  // namespace ys::analysis

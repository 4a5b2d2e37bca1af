#include "yieldscale/campaign/status_export.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

struct PointCount {
  long total = 0, done = 0, ms = 0, censored = 0, failed = 0;
  double wall_s = 0.0;
};

// A database is recognised by its SQLite header, whatever its name; anything else is a campaign file.
bool is_sqlite_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, sizeof head);
  return in && std::string(head, sizeof head) == std::string("SQLite format 3\0", 16);
}

std::string csv_quote(const std::string& t) {
  if (t.find_first_of(",\"\n") == std::string::npos) return t;
  std::string quoted = "\"";
  for (char ch : t) {
    if (ch == '"') quoted.push_back('"');
    quoted.push_back(ch);
  }
  return quoted + "\"";
}

std::string csv_json(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmt::format("{}", v.get<double>());  // shortest exact
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_string()) return csv_quote(v.get<std::string>());
  return csv_quote(v.dump());
}

// The flat columns a trial's result adds to the CSV export: every parameter (geometry, seed, the
// physics keys and derived values; not those that are table columns already) and every scalar of
// the microstructure of the two MS packings, prefixed initial_ and final_.
std::vector<std::pair<std::string, nlohmann::json>> flat_result(
    const nlohmann::json& r, const std::vector<std::string>& taken) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  if (const auto it = r.find("params"); it != r.end() && it->is_object())
    for (const auto& [k, v] : it->items())
      if (std::find(taken.begin(), taken.end(), k) == taken.end() && !v.is_structured())
        out.emplace_back(k, v);
  for (const char* which : {"initial", "final"}) {
    const auto it = r.find(std::string("micro_") + which);
    if (it == r.end() || !it->is_object()) continue;
    for (const auto& [k, v] : it->items())
      if (!v.is_structured()) out.emplace_back(fmt::format("{}_{}", which, k), v);
  }
  return out;
}

template <class T>
nlohmann::json field(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

// The trials table's columns but `result`, in the table's order, as JSON values (null: NULL).
const std::vector<std::string>& row_columns() {
  static const std::vector<std::string> names{"L",
                                              "sigma",
                                              "trial",
                                              "dim",
                                              "status",
                                              "reason",
                                              "gamma_ms",
                                              "censored",
                                              "y_initial",
                                              "y_final",
                                              "plate_dx",
                                              "prep_steps",
                                              "shear_steps",
                                              "prep_time",
                                              "shear_time",
                                              "grain_residual",
                                              "plate_residual",
                                              "prep_wall_s",
                                              "shear_wall_s",
                                              "wall_s",
                                              "finished_at"};
  return names;
}
std::vector<nlohmann::json> row_fields(const TrialRow& r) {
  return {r.key.L,
          r.key.sigma,
          r.key.trial,
          r.dim,
          r.status,
          r.reason,
          field(r.gamma_ms),
          static_cast<long long>(r.censored),
          field(r.y_initial),
          field(r.y_final),
          field(r.plate_dx),
          field(r.prep_steps),
          field(r.shear_steps),
          field(r.prep_time),
          field(r.shear_time),
          field(r.grain_residual),
          field(r.plate_residual),
          field(r.prep_wall_s),
          field(r.shear_wall_s),
          field(r.wall_s),
          r.finished_at};
}

}  // namespace

void print_status(const std::string& target, std::ostream& out) {
  std::string db_path = target;
  nlohmann::json grid;
  if (!is_sqlite_file(target)) {
    const CampaignSpec spec = load_campaign(target);
    db_path = spec.db_path;
    grid = spec.grid();
    if (!std::filesystem::exists(db_path)) {
      long total = 0;
      for (std::size_t i = 0; i < grid.at("L").size(); ++i)
        total += static_cast<long>(grid.at("sigma").size()) * grid.at("trials").get<long>();
      out << fmt::format(
          "campaign '{}' ({}): its database {} does not exist yet, so no trial has "
          "run (0/{} done); start it with: yieldscale campaign run {}\n",
          spec.name, target, db_path, total, target);
      return;
    }
  }
  const auto store = Store::open(db_path, true);
  if (grid.is_null() && !store->meta("grid").empty())
    grid = nlohmann::json::parse(store->meta("grid"));
  std::map<std::pair<int, double>, PointCount> points;
  if (!grid.is_null())
    for (int L : grid.at("L"))
      for (double s : grid.at("sigma")) points[{L, s}].total = grid.at("trials").get<long>();
  for (const PointSummary& s : store->point_summaries()) {
    PointCount& p = points[{s.L, s.sigma}];
    p.done = s.done;
    p.ms = s.ms;
    p.censored = s.censored;
    p.failed = s.failed;
    p.wall_s = s.wall_s;
  }
  out << fmt::format("campaign '{}' ({}), schema {}, {}\n", store->meta("name"), db_path,
                     kSchemaVersion, store->meta("code_version"));
  out << fmt::format("{:>6} {:>10} {:>13} {:>6} {:>9} {:>7} {:>10}\n", "L", "sigma", "done/total",
                     "ms", "censored", "failed", "time_s");
  PointCount sum;
  for (const auto& [key, p] : points) {
    out << fmt::format("{:>6} {:>10.6g} {:>13} {:>6} {:>9} {:>7} {:>10.2f}\n", key.first,
                       key.second, fmt::format("{}/{}", p.done, p.total), p.ms, p.censored,
                       p.failed, p.wall_s);
    sum.total += std::max(p.total, p.done);
    sum.done += p.done;
    sum.ms += p.ms;
    sum.censored += p.censored;
    sum.failed += p.failed;
    sum.wall_s += p.wall_s;
  }
  out << fmt::format("{:>17} {:>13} {:>6} {:>9} {:>7} {:>10.2f}\n", "all",
                     fmt::format("{}/{}", sum.done, sum.total), sum.ms, sum.censored, sum.failed,
                     sum.wall_s);
}

void export_trials(const std::string& db_path, const std::string& format, std::ostream& out) {
  if (format != "csv" && format != "json")
    throw io::ConfigError(fmt::format("--format '{}': allowed: csv, json", format));
  const auto store = Store::open(db_path, true);
  // Both formats have the same flat columns: every column but the full result JSON, then the
  // result's flat columns (flat_result): their union over the trials, in order of first
  // appearance; a trial without one leaves it empty / null (e.g. final_* of a censored trial).
  const std::vector<std::string>& taken = row_columns();
  std::vector<std::vector<nlohmann::json>> rows;
  std::vector<std::map<std::string, nlohmann::json>> extra;
  std::vector<std::string> extra_names;
  store->for_each_trial({}, [&](TrialRow&& t) {
    rows.push_back(row_fields(t));
    std::map<std::string, nlohmann::json> e;
    nlohmann::json result;
    try {
      result = nlohmann::json::parse(t.result);
    } catch (const nlohmann::json::exception& err) {
      throw io::ConfigError(fmt::format(
          "{}: trial (L {}, Sigma {}, trial {}) has a damaged result (not JSON: {}); delete "
          "that row and rerun `campaign run` to redo it",
          db_path, t.key.L, t.key.sigma, t.key.trial, err.what()));
    }
    for (auto& [k, v] : flat_result(result, taken)) {
      if (std::find(extra_names.begin(), extra_names.end(), k) == extra_names.end())
        extra_names.push_back(k);
      e[k] = std::move(v);
    }
    extra.push_back(std::move(e));
  });
  if (format == "csv") {
    for (std::size_t i = 0; i < taken.size(); ++i) out << (i ? "," : "") << taken[i];
    for (const auto& k : extra_names) out << "," << k;
    out << "\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      for (std::size_t i = 0; i < rows[r].size(); ++i)
        out << (i ? "," : "") << csv_json(rows[r][i]);
      for (const auto& k : extra_names) {
        const auto it = extra[r].find(k);
        out << "," << (it == extra[r].end() ? "" : csv_json(it->second));
      }
      out << "\n";
    }
    return;
  }
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < taken.size(); ++i) row[taken[i]] = rows[r][i];
    for (const auto& k : extra_names) {
      const auto it = extra[r].find(k);
      row[k] = it == extra[r].end() ? nullptr : it->second;
    }
    all.push_back(std::move(row));
  }
  out << all.dump(1) << "\n";
}

}  // namespace ys::campaign

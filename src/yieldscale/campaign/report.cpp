#include "yieldscale/campaign/report.hpp"

#include <filesystem>
#include <fstream>
#include <map>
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

std::string csv_field(const Stmt& q, int c) {
  switch (q.column_type(c)) {
    case Stmt::Type::null: return "";
    case Stmt::Type::integer: return std::to_string(q.column_int(c));
    case Stmt::Type::real: return fmt::format("{}", q.column_double(c));  // shortest exact
    default: {
      const std::string t = q.column_text(c);
      if (t.find_first_of(",\"\n") == std::string::npos) return t;
      std::string quoted = "\"";
      for (char ch : t) {
        if (ch == '"') quoted.push_back('"');
        quoted.push_back(ch);
      }
      quoted.push_back('"');
      return quoted;
    }
  }
}

nlohmann::json json_field(const Stmt& q, int c) {
  switch (q.column_type(c)) {
    case Stmt::Type::null: return nullptr;
    case Stmt::Type::integer: return q.column_int(c);
    case Stmt::Type::real: return q.column_double(c);
    default: return q.column_text(c);
  }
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
      out << fmt::format("campaign '{}' ({}): its database {} does not exist yet, so no trial has "
                         "run (0/{} done); start it with: yieldscale campaign run {}\n",
                         spec.name, target, db_path, total, target);
      return;
    }
  }
  const auto store = Store::open(db_path, true);
  if (grid.is_null() && !store->meta("grid").empty()) grid = nlohmann::json::parse(store->meta("grid"));
  std::map<std::pair<int, double>, PointCount> points;
  if (!grid.is_null())
    for (int L : grid.at("L"))
      for (double s : grid.at("sigma")) points[{L, s}].total = grid.at("trials").get<long>();
  Stmt q(store->db(),
         "SELECT L, sigma, COUNT(*), SUM(status = 'ms'), SUM(status = 'censored'), "
         "SUM(status = 'failed'), TOTAL(wall_s) FROM trials GROUP BY L, sigma");
  while (q.step()) {
    PointCount& p = points[{static_cast<int>(q.column_int(0)), q.column_double(1)}];
    p.done = q.column_int(2);
    p.ms = q.column_int(3);
    p.censored = q.column_int(4);
    p.failed = q.column_int(5);
    p.wall_s = q.column_double(6);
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
  Stmt q(store->db(), "SELECT * FROM trials ORDER BY L, sigma, trial");
  const int n = q.column_count();
  if (format == "csv") {
    std::vector<int> cols;  // every column but the full result JSON
    for (int c = 0; c < n; ++c)
      if (q.column_name(c) != "result") cols.push_back(c);
    for (std::size_t i = 0; i < cols.size(); ++i)
      out << (i ? "," : "") << q.column_name(cols[i]);
    out << "\n";
    while (q.step()) {
      for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << csv_field(q, cols[i]);
      out << "\n";
    }
    return;
  }
  nlohmann::json rows = nlohmann::json::array();
  while (q.step()) {
    nlohmann::json row;
    for (int c = 0; c < n; ++c)
      row[q.column_name(c)] = q.column_name(c) == "result"
                                  ? nlohmann::json::parse(q.column_text(c))
                                  : json_field(q, c);
    rows.push_back(std::move(row));
  }
  out << rows.dump(1) << "\n";
}

}  // namespace ys::campaign

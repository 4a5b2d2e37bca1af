// analysis.json, points.csv (one row per point, its scalar fields) and fss_scan.csv (one row
// per scan fit), as docs/analysis-json.md describes. null is written as an empty CSV field.
#include "yieldscale/analysis/write_analysis.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "yieldscale/analysis/analyze.hpp"

namespace ys::analysis {

namespace {

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

void write_rows(std::ostream& f, const std::vector<std::string>& header,
                const std::vector<std::vector<std::string>>& rows) {
  for (std::size_t k = 0; k < header.size(); ++k) f << (k ? "," : "") << header[k];
  f << '\n';
  for (const auto& r : rows) {
    for (std::size_t k = 0; k < r.size(); ++k) f << (k ? "," : "") << r[k];
    f << '\n';
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> analysis_files(const nlohmann::json& analysis) {
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("analysis.json", analysis.dump(2) + "\n");

  const std::vector<std::string> ph{
      "geometry",       "dim",       "L",        "sigma",       "n",        "n_ms",
      "n_censored",     "n_failed",  "mean",     "sem",         "mean_mle", "sem_mle",
      "sem_mle_fisher", "median_km", "rmean_km", "sem_rmean_km"};
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : analysis.at("points")) {
    std::vector<std::string> r;
    for (const auto& k : ph) r.push_back(cell(p.at(k)));
    r.push_back(cell(p.at("exp_gof").at("statistic")));
    r.push_back(cell(p.at("exp_gof").at("p_value")));
    rows.push_back(r);
  }
  std::vector<std::string> header = ph;
  header.insert(header.end(), {"exp_gof_statistic", "exp_gof_p_value"});
  std::ostringstream pf;
  write_rows(pf, header, rows);
  files.emplace_back("points.csv", pf.str());

  const std::vector<std::string> sh{
      "x_max", "L_min",   "n_points",     "n_params",         "dof",  "sigma_c",    "sigma_c_err",
      "nu",    "nu_err",  "beta_over_nu", "beta_over_nu_err", "chi2", "chi2_per_n", "converged",
      "good",  "settled", "acceptable",   "headline"};
  rows.clear();
  for (const auto& fss : analysis.at("fss")) {
    for (const auto& e : fss.at("scan")) {
      std::vector<std::string> r{cell(fss.at("geometry")), cell(fss.at("dim")),
                                 cell(fss.at("estimator"))};
      for (const auto& k : sh) r.push_back(e.contains(k) ? cell(e.at(k)) : "");
      for (std::size_t k = 0; k < 4; ++k) {
        r.push_back(e.at("poly").is_null() ? "" : cell(e.at("poly").at(k)));
      }
      rows.push_back(r);
    }
  }
  header = {"geometry", "dim", "estimator"};
  header.insert(header.end(), sh.begin(), sh.end());
  header.insert(header.end(), {"a0", "a1", "a2", "a3"});
  std::ostringstream sf;
  write_rows(sf, header, rows);
  files.emplace_back("fss_scan.csv", sf.str());
  return files;
}

void write_analysis(const nlohmann::json& analysis, const std::string& out_dir) {
  const std::filesystem::path dir(out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + out_dir + ": " + ec.message());
  for (const auto& [name, text] : analysis_files(analysis)) {
    std::ofstream f(dir / name, std::ios::binary);
    f << text;
    f.close();  // a full disk shows here (or in the write): never a silent truncated file
    if (!f) throw std::runtime_error("writing " + (dir / name).string() + " failed (disk full?)");
  }
}

}  // namespace ys::analysis

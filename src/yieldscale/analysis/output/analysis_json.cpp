// analysis.json: the top level, the points, nu_J and the blocks that are not the headline's.
#include "yieldscale/analysis/output/analysis_json.hpp"

#include "yieldscale/analysis/output/json_util.hpp"
#include "yieldscale/analysis/procedure/plan.hpp"

namespace ys::analysis {

namespace {

nlohmann::json pair_or_null(const std::array<double, 2>& v) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1])) return nullptr;
  return {v[0], v[1]};
}

nlohmann::json to_json(const Profile1D& p) {
  return {{"x", num_array(p.x)},
          {"delta", num_array(p.delta)},
          {"best", num(p.best)},
          {"interval_68", pair_or_null(p.i68)},
          {"interval_95", pair_or_null(p.i95)},
          {"open_68", {p.open_lo68, p.open_hi68}},
          {"open_95", {p.open_lo95, p.open_hi95}}};
}

nlohmann::json edge_name(int edge) {
  if (edge < 0) return "lower";
  if (edge > 0) return "upper";
  return nullptr;
}

nlohmann::json to_json(const NuProfileWindow& w, bool has_reference) {
  const NuProfile& p = w.profile;
  const NuProfileAt& at_ref = w.at_reference;
  return {{"n_points", p.n_points},
          {"dof", p.dof},
          {"sigma_c_range", {num(p.sigma_c_lo), num(p.sigma_c_hi)}},
          {"chi2", num_array(p.chi2)},
          {"sigma_c", num_array(p.sigma_c)},
          {"beta_over_nu", num_array(p.beta_over_nu)},
          {"chi2_min", num(p.chi2_min)},
          {"nu_best", num(p.nu_best)},
          {"scale", num(p.scale)},
          {"nu_interval", {num(p.nu_lo), num(p.nu_hi)}},
          {"sigma_c_best", num(p.sigma_c_best)},
          {"sigma_c_at_edge", edge_name(p.sigma_c_edge)},
          {"delta_at_reference_nu", num(at_ref.delta)},
          {"sigma_c_at_reference_nu", num(at_ref.sigma_c)},
          {"sigma_c_at_edge_at_reference_nu",
           has_reference ? edge_name(at_ref.sigma_c_edge) : nullptr}};
}

nlohmann::json micro_json(const std::map<std::string, MeanSem>& micro) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, m] : micro) {
    out[key] = {{"mean", num(m.mean)}, {"sem", num(m.sem)}, {"n", m.n}};
  }
  return out;
}

}  // namespace

nlohmann::json to_json(const AnalysisResult& r) {
  nlohmann::json out = {{"schema", 1},
                        {"analysis_plan", kAnalysisPlanVersion},
                        {"version", r.version},
                        {"source", r.source},
                        {"sources", r.sources},
                        {"mixed_keys", r.mixed_keys},
                        {"observable", r.observable},
                        {"points", nlohmann::json::array()},
                        {"fss", nlohmann::json::array()},
                        {"nu_J", nlohmann::json::array()},
                        {"reference", reference_table_json()}};
  for (const PointStats& p : r.points) out["points"].push_back(to_json(p));
  for (const FssResult& f : r.fss) out["fss"].push_back(to_json(f));
  for (const NuJEntry& e : r.nu_J) out["nu_J"].push_back(to_json(e));
  std::vector<std::string> warnings;
  for (const Warning& w : r.diagnostics.warnings) warnings.push_back(w.message());
  out["warnings"] = warnings;
  return out;
}

nlohmann::json to_json(const PointStats& p) {
  nlohmann::json cens = nlohmann::json::array();
  for (bool b : p.censored) cens.push_back(b);
  return {{"geometry", p.geometry},
          {"dim", p.dim},
          {"L", p.L},
          {"sigma", p.sigma},
          {"n", p.n},
          {"n_ms", p.n_ms},
          {"n_censored", p.n_censored},
          {"n_failed", p.n_failed},
          {"mean", num(p.plain.mean)},
          {"sem", num(p.plain.sem)},
          {"mean_mle", num(p.mle.mean)},
          {"sem_mle", num(p.mle.sem)},
          {"sem_mle_fisher", num(p.mle_fisher.sem)},
          {"median_km", num(p.km.median)},
          {"rmean_km", num(p.km.rmean)},
          {"sem_rmean_km", num(p.km.rmean_sem)},
          {"exp_gof",
           {{"statistic", num(p.gof.statistic)},
            {"p_value", num(p.gof.p_value)},
            {"n_resamples", p.gof_resamples},
            {"test", "KS (Lilliefors-corrected by parametric bootstrap)"}}},
          {"gammas", num_array(p.gammas)},
          {"censored", cens},
          {"km", {{"t", num_array(p.km.t)}, {"S", num_array(p.km.S)}}},
          {"micro", micro_json(p.micro)},
          {"flow_profile", p.flow ? to_json(*p.flow) : nlohmann::json(nullptr)}};
}

nlohmann::json to_json(const PooledProfile& p) {
  return {{"y", num_array(p.y)},
          {"u", num_array(p.u)},
          {"wall_slip", num(p.wall_slip)},
          {"plate_slip", num(p.plate_slip)},
          {"nonlinearity", num(p.nonlinearity)},
          {"deviation", num(p.deviation)},
          {"plate_dx", num(p.plate_dx)},
          {"n", p.n}};
}

nlohmann::json to_json(const NuJEntry& e) {
  return nlohmann::json{{"geometry", e.geometry},
                        {"dim", e.dim},
                        {"phi_J", num(e.fit.phi_J)},
                        {"phi_J_fitted", e.fit.phi_J_fitted},
                        {"nu_J", num(e.fit.nu_J)},
                        {"nu_J_err", num(e.fit.nu_J_err)},
                        {"L", e.L},
                        {"phi_ms", num_array(e.phi_ms)},
                        {"phi_ms_sem", num_array(e.phi_ms_sem)}};
}

nlohmann::json to_json(const PointCorrelationSummary& s) {
  nlohmann::json out = {
      {"model", s.used ? "paired" : "diagonal"},
      {"scale", s.scale},
      {"description",
       s.used ? "generalised chi2 with the correlation of the points of one size (the same "
                "packings), from the trials' influence on each log-mean"
              : "every point independent (--covariance diagonal)"},
      {"not_positive_definite", s.not_positive_definite},
      {"sizes", nlohmann::json::array()}};
  for (const PointCorrelationSize& z : s.sizes) {
    nlohmann::json sig = nlohmann::json::array(), rho = nlohmann::json::array();
    for (double x : z.sigma) sig.push_back(x);
    for (double x : z.rho_next) rho.push_back(x);
    out["sizes"].push_back({{"L", z.L}, {"sigma", sig}, {"rho_next", rho}});
  }
  return out;
}

nlohmann::json to_json(const NuProfileBlock& b) {
  const bool has_ref = b.reference.has_value();
  nlohmann::json out = {
      {"nu", num_array(b.grid)},
      {"reference_nu", has_ref ? num((*b.reference)[1]) : nlohmann::json(nullptr)},
      {"level", "Delta chi2 / scale <= 1, scale = max(1, chi2_min/dof)"},
      {"windows", nlohmann::json::array()},
      {"reference_window", nullptr}};
  for (const NuProfileWindow& w : b.windows) {
    nlohmann::json j = to_json(w, has_ref);
    j["selected_by"] = nlohmann::json::array();
    for (const WindowId& id : w.selected_by) {
      j["selected_by"].push_back({{"x_max", id.x_max}, {"L_min", id.L_min}});
    }
    out["windows"].push_back(j);
  }
  if (b.reference_window) {
    out["reference_window"] = to_json(*b.reference_window, has_ref);
    out["reference_window"]["x_max"] = b.reference_x_max;
    out["reference_window"]["sigma_c_centre"] = (*b.reference)[0];
  }
  return out;
}

nlohmann::json to_json(const ProfileResult& r) {
  if (!r.ok) return nullptr;
  return {{"n_points", r.n_points},
          {"dof", r.dof},
          {"chi2_min", num(r.chi2_min)},
          {"scale", num(r.scale)},
          {"sigma_c", to_json(r.sigma_c)},
          {"nu", to_json(r.nu)},
          {"beta_over_nu", to_json(r.beta_over_nu)},
          {"contour",
           {{"sigma_c", num_array(r.grid_sigma_c)},
            {"nu", num_array(r.grid_nu)},
            {"beta_over_nu", num_array(r.grid_bn)},
            {"delta_sigma_c_nu", num_array(r.delta_sc_nu)},
            {"delta_sigma_c_beta_over_nu", num_array(r.delta_sc_bn)}}}};
}

nlohmann::json to_json(const CurvatureEstimate& c) {
  nlohmann::json triples = nlohmann::json::array();
  for (const auto& t : c.triples) {
    triples.push_back({{"L", {t.L1, t.L2, t.L3}},
                       {"sigma", t.sigma},
                       {"kappa", num_array(t.kappa)},
                       {"sigma_c", num(t.sigma_c)}});
  }
  auto interval = [](const SelectionFree& s) -> nlohmann::json {
    if (!s.determined) return nullptr;
    return {s.lo, s.hi};
  };
  return {{"method",
           "sign change (negative to positive with increasing Sigma) of the curvature of "
           "ln <gamma_ms> against ln L over three consecutive sizes; the largest triple"},
          {"sigma_c", num(c.sigma_c)},
          {"L", {c.L1, c.L2, c.L3}},
          {"interval_68", interval(c.i68)},
          {"interval_95", interval(c.i95)},
          {"n_resamples", c.i68.n_total},
          {"n_ok", c.i68.n_ok},
          {"triples", triples}};
}

nlohmann::json to_json(const std::optional<ReferenceCheck>& c) {
  if (!c) return nullptr;
  return {{"sigma_c", c->p.sigma_c},
          {"nu", c->p.nu},
          {"beta_over_nu", c->p.beta_over_nu},
          {"x_max", c->x_max},
          {"L_min", nullptr},
          {"n_points", c->n_points},
          {"dof", c->dof},
          {"chi2", c->chi2},
          {"chi2_per_n", c->chi2 / c->dof},
          {"poly", {c->p.poly[0], c->p.poly[1], c->p.poly[2], c->p.poly[3]}},
          {"fixed", true}};
}

nlohmann::json reference_table_json() {
  nlohmann::json out = nlohmann::json::object();
  for (const ReferenceValues& r : reference_values()) {
    const auto& v = r.values;
    out[r.key] = {{"sigma_c", {v[0][0], v[0][1]}},
                  {"nu", {v[1][0], v[1][1]}},
                  {"beta_over_nu", {v[2][0], v[2][1]}}};
  }
  return out;
}

}  // namespace ys::analysis

// analysis.json "fss[].headline" (docs/analysis-json.md "The headline estimate").
#include "yieldscale/analysis/output/analysis_json.hpp"
#include "yieldscale/analysis/output/json_util.hpp"

namespace ys::analysis {

namespace {

constexpr const char* kKeys[3] = {"sigma_c", "nu", "beta_over_nu"};

nlohmann::json pair_json(const std::array<double, 2>& v) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1])) return nullptr;
  return {v[0], v[1]};
}

nlohmann::json value_json(const ValueEstimate& ve) {
  const Uncertainty& u = ve.u;
  nlohmann::json out = {{"value", num(u.value)},
                        {"stat", num(u.stat)},
                        {"sys", num(u.sys)},
                        {"err", num(u.err)},
                        {"interval_68", pair_json(u.i68)},
                        {"interval_95", pair_json(u.i95)},
                        {"open_68", {u.open68[0], u.open68[1]}},
                        {"open_95", {u.open95[0], u.open95[1]}},
                        {"determined", std::isfinite(u.i68[0]) && !u.open68[0] && !u.open68[1]},
                        {"bootstrap_interval_68", pair_json(u.boot68)},
                        {"bootstrap_interval_95", pair_json(u.boot95)},
                        {"fit_err", num(ve.fit_err)},
                        {"status", ve.status}};
  if (const auto& p = ve.profile) {
    out["profile_interval_68"] = pair_json(p->i68);
    out["profile_interval_95"] = pair_json(p->i95);
    out["profile_open_68"] = {p->open_lo68, p->open_hi68};
    out["profile_open_95"] = {p->open_lo95, p->open_hi95};
  }
  return out;
}

nlohmann::json bootstrap_json(const HeadlineBootstrap& b) {
  return {{"n_resamples", b.n_resamples},
          {"n_ok", b.n_ok},
          {"failed_counted_outside", true},
          {"failures", b.failures},
          {"same_window_fraction", b.n_ok > 0 ? num(static_cast<double>(b.n_same_window) / b.n_ok)
                                              : nlohmann::json(nullptr)}};
}

nlohmann::json correction_json(const CorrectionResult& c) {
  nlohmann::json out = {
      {"omega", num(c.omega)},
      {"c", nullptr},
      {"c_err", nullptr},
      {"chi2", nullptr},
      {"dof", c.dof},
      {"scale", nullptr},
      {"delta_chi2", nullptr},
      {"p_value", nullptr},
      {"sigma_c", nullptr},
      {"nu", nullptr},
      {"beta_over_nu", nullptr},
      {"significant", false},
      {"moves", false},
      {"converged", c.converged},
      {"reason", c.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.reason)}};
  if (!c.converged) return out;
  out["c"] = num(c.c);
  out["c_err"] = num(c.c_err);
  out["chi2"] = num(c.chi2);
  out["scale"] = c.scale;
  out["delta_chi2"] = num(c.delta_chi2);
  out["p_value"] = num(c.p_value);
  out["significant"] = c.significant;
  for (std::size_t k = 0; k < 3; ++k) {
    const CorrectionValue& v = c.values[k];
    out[kKeys[k]] = {{"value", num(v.value)},
                     {"err", num(v.err)},
                     {"shift", num(v.shift)},
                     {"shift_sd", num(v.shift_sd)}};
  }
  out["moves"] = c.moves;
  return out;
}

nlohmann::json reference_json(const ReferenceComparison& r) {
  return {{"chi2_fixed", num(r.chi2_fixed)},
          {"chi2_fit", num(r.chi2_fit)},
          {"scale", r.scale},
          {"delta_chi2", num(r.delta_chi2)},
          {"dof", 3},
          {"p_value", num(r.p_value)},
          {"sigma_c", r.reference[0]},
          {"nu", r.reference[1]},
          {"beta_over_nu", r.reference[2]}};
}

nlohmann::json optional_text(const std::optional<std::string>& s) {
  return s ? nlohmann::json(*s) : nlohmann::json(nullptr);
}

// The parts only a headline window has.
void window_parts(const HeadlineEstimate& h, nlohmann::json& out) {
  out["window"] = to_json(*h.window);
  out["window"]["p_value"] = num(h.window_p_value);
  out["consistent"] = h.consistent;
  nlohmann::json fixed = nlohmann::json::array();
  for (const FixedPointRow& f : h.other_fixed_points) {
    nlohmann::json j = to_json(f.entry);
    j["acceptable"] = f.rejected.empty();
    j["rejected"] = f.rejected.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.rejected);
    fixed.push_back(j);
  }
  out["other_fixed_points"] = fixed;
  for (std::size_t k = 0; k < 3; ++k) out[kKeys[k]] = value_json(h.values[k]);
  if (h.bootstrap) out["bootstrap"] = bootstrap_json(*h.bootstrap);
  out["parameter_correlation"] = {
      {"names", {"sigma_c", "nu", "beta_over_nu"}},
      {"matrix", num_array({h.parameter_correlation.begin(), h.parameter_correlation.end()})}};
  if (h.drift_window) {
    out["drift_window"] = {{"x_max", h.drift_window->x_max}, {"L_min", h.drift_window->L_min}};
  }
  if (h.correction) out["correction_to_scaling"] = correction_json(*h.correction);
  if (h.reference_comparison) out["reference_comparison"] = reference_json(*h.reference_comparison);
}

}  // namespace

nlohmann::json to_json(const HeadlineEstimate& h) {
  nlohmann::json out = {{"sigma_c", nullptr},
                        {"nu", nullptr},
                        {"beta_over_nu", nullptr},
                        {"window", nullptr},
                        {"consistent", false},
                        {"n_acceptable_windows", h.n_acceptable_windows},
                        {"n_windows", h.n_windows},
                        {"bootstrap", nullptr},
                        {"reference_comparison", nullptr},
                        {"rule", h.rule},
                        {"correction_to_scaling", nullptr},
                        {"reason", optional_text(h.reason)},
                        {"hint", optional_text(h.hint)}};
  if (!h.window) {
    out["rejections"] = h.rejections;
    return out;
  }
  window_parts(h, out);
  return out;
}

}  // namespace ys::analysis

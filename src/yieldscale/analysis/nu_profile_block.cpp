#include <algorithm>
#include <map>

#include "yieldscale/analysis/json_util.hpp"
#include "yieldscale/analysis/nu_profile.hpp"

namespace ys::analysis {

namespace {

nlohmann::json edge_name(int edge) {
  if (edge < 0) return "lower";
  if (edge > 0) return "upper";
  return nullptr;
}

nlohmann::json profile_json(const std::vector<ScalingPoint>& sel, const NuProfile& p,
                            const std::optional<std::array<double, 3>>& ref,
                            const NuProfileOptions& opt) {
  const NuProfileAt at_ref = ref ? nu_profile_at(sel, p, (*ref)[1], opt) : NuProfileAt{};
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
          {"sigma_c_at_edge_at_reference_nu", ref ? edge_name(at_ref.sigma_c_edge) : nullptr}};
}

}  // namespace

nlohmann::json nu_profile_block(const std::vector<ScalingPoint>& pts,
                                const std::vector<ScanEntry>& scan,
                                const std::optional<std::array<double, 3>>& ref, double ref_x_max,
                                const NuProfileOptions& opt) {
  nlohmann::json out = {{"nu", num_array(nu_grid(opt))},
                        {"reference_nu", ref ? num((*ref)[1]) : nlohmann::json(nullptr)},
                        {"level", "Delta chi2 / scale <= 1, scale = max(1, chi2_min/dof)"},
                        {"windows", nlohmann::json::array()},
                        {"reference_window", nullptr}};
  // One profile per distinct point set, in scan order.
  std::map<std::vector<std::size_t>, std::size_t> seen;
  for (const ScanEntry& e : scan) {
    std::vector<std::size_t> key = e.selected;
    std::sort(key.begin(), key.end());
    const nlohmann::json w = {{"x_max", e.x_max}, {"L_min", e.L_min}};
    if (const auto it = seen.find(key); it != seen.end()) {
      out["windows"][it->second]["selected_by"].push_back(w);
      continue;
    }
    std::vector<ScalingPoint> sel;
    for (std::size_t i : key) sel.push_back(pts[i]);
    const NuProfile p = nu_profile(sel, opt);
    if (!p.ok) continue;
    nlohmann::json j = profile_json(sel, p, ref, opt);
    j["selected_by"] = nlohmann::json::array({w});
    seen[key] = out["windows"].size();
    out["windows"].push_back(j);
  }
  if (ref) {
    std::vector<ScalingPoint> sel;
    for (std::size_t i : select_points(pts, (*ref)[0], ref_x_max, 0)) sel.push_back(pts[i]);
    const NuProfile p = nu_profile(sel, opt);
    if (p.ok) {
      out["reference_window"] = profile_json(sel, p, ref, opt);
      out["reference_window"]["x_max"] = ref_x_max;
      out["reference_window"]["sigma_c_centre"] = (*ref)[0];
    }
  }
  return out;
}

}  // namespace ys::analysis

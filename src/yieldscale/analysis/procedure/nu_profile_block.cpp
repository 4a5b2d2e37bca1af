#include <algorithm>
#include <map>

#include "yieldscale/analysis/fit/nu_profile.hpp"

namespace ys::analysis {

NuProfileBlock nu_profile_block(const std::vector<ScalingPoint>& pts,
                                const std::vector<ScanEntry>& scan,
                                const std::optional<std::array<double, 3>>& ref, double ref_x_max,
                                const NuProfileOptions& opt) {
  NuProfileBlock out;
  out.grid = nu_grid(opt);
  out.reference = ref;
  out.reference_x_max = ref_x_max;
  auto profiled = [&](const std::vector<ScalingPoint>& sel, const NuProfile& p) {
    NuProfileWindow w;
    w.profile = p;
    if (ref) w.at_reference = nu_profile_at(sel, p, (*ref)[1], opt);
    return w;
  };
  // One profile per distinct point set, in scan order.
  std::map<std::vector<std::size_t>, std::size_t> seen;
  for (const ScanEntry& e : scan) {
    std::vector<std::size_t> key = e.selected;
    std::sort(key.begin(), key.end());
    const WindowId w{e.x_max, e.L_min};
    if (const auto it = seen.find(key); it != seen.end()) {
      out.windows[it->second].selected_by.push_back(w);
      continue;
    }
    std::vector<ScalingPoint> sel;
    for (std::size_t i : key) sel.push_back(pts[i]);
    const NuProfile p = nu_profile(sel, opt);
    if (!p.ok) continue;
    seen[key] = out.windows.size();
    out.windows.push_back(profiled(sel, p));
    out.windows.back().selected_by.push_back(w);
  }
  if (ref) {
    std::vector<ScalingPoint> sel;
    for (std::size_t i : select_points(pts, (*ref)[0], ref_x_max, 0)) sel.push_back(pts[i]);
    const NuProfile p = nu_profile(sel, opt);
    if (p.ok) out.reference_window = profiled(sel, p);
  }
  return out;
}

}  // namespace ys::analysis

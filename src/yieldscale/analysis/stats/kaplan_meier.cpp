#include "yieldscale/analysis/stats/kaplan_meier.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "yieldscale/analysis/stats/ensemble_stats.hpp"

namespace ys::analysis {

namespace {

struct Event {
  double t;
  int at_risk;  // n_k: values >= t
  int deaths;   // d_k: uncensored values == t
};

}  // namespace

KaplanMeier kaplan_meier(const std::vector<double>& values, const std::vector<bool>& censored) {
  if (values.size() != censored.size()) {
    throw std::invalid_argument("kaplan_meier: values and censored flags differ in length");
  }
  KaplanMeier km{{0.0}, {1.0}, kNaN, kNaN, kNaN};
  const int n = static_cast<int>(values.size());
  if (n == 0) return km;
  // A NaN would never equal itself in the grouping loop below (it hung there) and breaks the
  // strict weak order std::sort needs: refuse non-finite values (the store and the CSV reader
  // name the trial before it gets here).
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(values[k]))
      throw std::invalid_argument("kaplan_meier: value " + std::to_string(k) + " is " +
                                  (std::isnan(values[k]) ? "NaN" : "infinite") +
                                  " (every strain must be finite)");
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });

  std::vector<Event> events;
  int i = 0;
  while (i < n) {
    const double t = values[order[i]];
    int deaths = 0;
    int j = i;
    for (; j < n && values[order[j]] == t; ++j) deaths += censored[order[j]] ? 0 : 1;
    if (j == i) ++j;  // cannot happen with finite values; never loop forever
    if (deaths > 0) events.push_back({t, n - i, deaths});
    i = j;
  }
  const double tau = values[order[n - 1]];

  // Product-limit estimate S(t_k) = prod_{j<=k} (1 - d_j/n_j).
  double s = 1.0;
  for (const Event& e : events) {
    s *= 1.0 - static_cast<double>(e.deaths) / e.at_risk;
    km.t.push_back(e.t);
    km.S.push_back(s);
    if (std::isnan(km.median) && s <= 0.5) km.median = e.t;
  }
  if (tau > km.t.back()) {
    km.t.push_back(tau);
    km.S.push_back(s);
  }

  // Restricted mean: area under the step function up to tau.
  km.rmean = 0.0;
  for (std::size_t k = 0; k + 1 < km.t.size(); ++k) km.rmean += km.S[k] * (km.t[k + 1] - km.t[k]);

  // Var(rmean) = sum_k A_k^2 d_k / (n_k (n_k - d_k)), A_k = integral of S from t_k to tau
  // (Klein & Moeschberger, Survival Analysis, eq. 4.5.2). Terms with n_k = d_k have A_k = 0.
  // A_k summed forward from t_k each time costs O(E^2) for E events: 82 % of `analyze` on 10^5
  // CSV trials, hours on 10^6. Up to kExactEvents events (every stored campaign's points) that sum
  // is kept as it was, so their analyses stay bitwise the same; beyond, the areas come from one
  // backward running sum (O(E); equal to rounding, KaplanMeier.LargeEnsemblesUseTheRunningSum).
  constexpr std::size_t kExactEvents = 2000;
  std::vector<double> tail;  // tail[m]: integral of S from km.t[m] to tau
  if (events.size() > kExactEvents) {
    tail.assign(km.t.size(), 0.0);
    for (std::size_t m = km.t.size() - 1; m-- > 0;)
      tail[m] = tail[m + 1] + km.S[m] * (km.t[m + 1] - km.t[m]);
  }
  double var = 0.0;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const Event& e = events[k];
    if (e.at_risk == e.deaths) continue;
    double area = 0.0;  // from t_k = km.t[k+1] to tau
    if (!tail.empty()) {
      area = tail[k + 1];
    } else {
      for (std::size_t m = k + 1; m + 1 < km.t.size(); ++m)
        area += km.S[m] * (km.t[m + 1] - km.t[m]);
    }
    var += area * area * e.deaths / (static_cast<double>(e.at_risk) * (e.at_risk - e.deaths));
  }
  if (n >= 2 && !events.empty()) km.rmean_sem = std::sqrt(var);
  return km;
}

}  // namespace ys::analysis

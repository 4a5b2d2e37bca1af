#include "yieldscale/analysis/stats/estimator.hpp"

#include <stdexcept>

#include "yieldscale/analysis/stats/kaplan_meier.hpp"

namespace ys::analysis {

Estimator parse_estimator(const std::string& name) {
  if (name == "mean_mle") return Estimator::mean_mle;
  if (name == "mean") return Estimator::mean;
  if (name == "rmean_km") return Estimator::rmean_km;
  throw std::runtime_error("unknown estimator '" + name + "' (use mean_mle, mean or rmean_km)");
}

std::string estimator_name(Estimator e) {
  switch (e) {
    case Estimator::mean_mle:
      return "mean_mle";
    case Estimator::mean:
      return "mean";
    case Estimator::rmean_km:
      return "rmean_km";
  }
  return "mean_mle";
}

MeanSem estimate(Estimator e, const std::vector<double>& values,
                 const std::vector<bool>& censored) {
  switch (e) {
    case Estimator::mean_mle:
      return exponential_mle_robust(values, censored);
    case Estimator::mean:
      return mean_sem(values);
    case Estimator::rmean_km: {
      const KaplanMeier km = kaplan_meier(values, censored);
      return {km.rmean, km.rmean_sem, static_cast<int>(values.size())};
    }
  }
  return {};
}

}  // namespace ys::analysis

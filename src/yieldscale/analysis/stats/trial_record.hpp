// One stored trial, as the analysis sees it. Filled by campaign/store (SQLite) or by tests.
// This header is the contract between the store and the analysis; keep it small.
#pragma once
#include <map>
#include <string>

#include "yieldscale/analysis/stats/pooled_flow.hpp"

namespace ys::analysis {

enum class TrialStatus { ms, censored, failed };

struct TrialRecord {
  std::string geometry = "shear";  // "shear" | "riverbed"
  int dim = 2;
  int L = 10;
  double sigma = 0.1;  // Sigma = tau/p (riverbed: Sigma')
  int trial = 0;       // trial index within the point
  // Which packings the trial index refers to: the store's position in a union of stores
  // (campaign/store_union.hpp), 0 for one store or a CSV file. Trial i of size L is the same
  // packing at every Sigma only within one set (two stores differ in seed or time step), so the
  // bootstrap pairs and the fits correlate only within a set.
  int packing_set = 0;
  TrialStatus status = TrialStatus::ms;
  // The trial's strain under its geometry's name: gamma_ms (simple shear, wall-free or not) or
  // delta_ms (riverbed) at MS; for a censored trial the strain reached when it was stopped (a
  // lower bound).
  // Failed trials carry no usable value and are only counted.
  double strain = 0.0;
  // Microstructure of the final MS packing (absent keys = not measured): phi_ms, sigma_xy_over_yy,
  // R_xy_over_yy, lambda_x, lambda_z, rho_x, rho_z, Z, Sigma_i, and the same with suffix "_initial"
  // for the isotropic packing.
  std::map<std::string, double> fields;
  // Simple shear: the stage's displacement by height band (analysis/flow_profile.hpp); empty
  // when not recorded (riverbed, stores made before it was).
  FlowSample flow;
};

}  // namespace ys::analysis

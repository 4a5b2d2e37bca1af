// Pooled displacement profiles and their slips (analysis/flow_profile.hpp) on profiles whose
// answer is known: linear no-slip, a plate sliding over a linear bulk, a slipping wall, and
// displacement weighting of trials.
#include <gtest/gtest.h>

#include <cmath>

#include "yieldscale/analysis/stats/pooled_flow.hpp"

namespace ys::analysis {
namespace {

// disp_b = U (c0 + c1 y_b) for 8 bands.
FlowSample line(double U, double c0, double c1) {
  FlowSample s;
  s.plate_dx = U;
  for (int b = 0; b < 8; ++b) s.disp.push_back(U * (c0 + c1 * (b + 0.5) / 8.0));
  return s;
}

TEST(FlowProfile, LinearNoSlipHasNoSlipAndNoDeviation) {
  const FlowSample a = line(2.0, 0.0, 1.0);
  const auto p = pool_profiles({&a});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->n, 1);
  EXPECT_NEAR(p->wall_slip, 0.0, 1e-14);
  EXPECT_NEAR(p->plate_slip, 0.0, 1e-14);
  EXPECT_NEAR(p->nonlinearity, 0.0, 1e-14);
  EXPECT_NEAR(p->deviation, 0.0, 1e-14);
  EXPECT_NEAR(p->u[7], 15.0 / 16.0, 1e-14);
}

TEST(FlowProfile, SlidingPlateAndSlippingWallAreMeasured) {
  const FlowSample plate = line(1.0, 0.0, 0.6);  // grains under the plate move 0.6 of it
  const auto p = pool_profiles({&plate});
  EXPECT_NEAR(p->plate_slip, 0.4, 1e-12);
  EXPECT_NEAR(p->wall_slip, 0.0, 1e-12);
  EXPECT_NEAR(p->deviation, 0.4 * 15.0 / 16.0, 1e-12);
  const FlowSample wall = line(1.0, 0.2, 0.8);  // the whole packing slides 0.2 on the wall
  const auto w = pool_profiles({&wall});
  EXPECT_NEAR(w->wall_slip, 0.2, 1e-12);
  EXPECT_NEAR(w->plate_slip, 0.0, 1e-12);
}

TEST(FlowProfile, CurvatureDoesNotCountAsSlip) {
  // u = y^2: no slip at either boundary, strongly nonlinear (the drag gradient in flow).
  FlowSample s;
  s.plate_dx = 1.0;
  for (int b = 0; b < 8; ++b) s.disp.push_back(std::pow((b + 0.5) / 8.0, 2));
  const auto p = pool_profiles({&s});
  // The two outer bands' straight line misses y^2 at the boundary by -3/(4 n^2) = -3/256 (n = 8
  // bands): a slip of 1 %, against the profile's 0.14 departure from a straight line.
  EXPECT_NEAR(p->wall_slip, -3.0 / 256.0, 1e-12);
  EXPECT_NEAR(p->plate_slip, 3.0 / 256.0, 1e-12);
  EXPECT_GT(p->nonlinearity, 0.05);
}

TEST(FlowProfile, TrialsArePooledByDisplacementAndBadSamplesSkipped) {
  const FlowSample big = line(9.0, 0.0, 1.0), small = line(1.0, 0.0, 0.0);
  FlowSample other_bands;
  other_bands.disp = {1.0, 2.0};
  other_bands.plate_dx = 5.0;
  const auto p = pool_profiles({&big, &small, &other_bands});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->n, 2);
  EXPECT_DOUBLE_EQ(p->plate_dx, 10.0);
  EXPECT_NEAR(p->u[7], 0.9 * 15.0 / 16.0, 1e-12);  // (9 * 15/16 + 0) / 10
  FlowSample still = line(0.0, 0.0, 1.0);
  EXPECT_FALSE(pool_profiles({&still}));
  EXPECT_FALSE(pool_profiles({}));
}

TEST(FlowProfile, ReadsTheTrialJson) {
  FlowSample s;
  EXPECT_FALSE(read_flow_sample(nlohmann::json(), s));
  const nlohmann::json j = {{"bands", 3}, {"disp", {0.5, nullptr, 2.5}}, {"plate_dx", 3.0}};
  ASSERT_TRUE(read_flow_sample(j, s));
  ASSERT_EQ(s.disp.size(), 3u);
  EXPECT_TRUE(std::isnan(s.disp[1]));
  EXPECT_EQ(s.plate_dx, 3.0);
}

}  // namespace
}  // namespace ys::analysis

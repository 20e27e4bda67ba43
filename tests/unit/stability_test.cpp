// Static stability: the neutral point of the Aerosonde from its published derivatives (closed
// form: the moment about a point moves with the normal force, x_np = x_ref + c Cm_alpha /
// CN_alpha with CN_alpha = CL_alpha + CD at small alpha), by the derivative and by the flight-
// test method (elevator-to-trim slopes extrapolated to zero).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis_test_support.hpp"
#include "fdmkit/analysis/stability.hpp"
#include "fdmkit/io/aircraft_toml.hpp"

namespace fdmkit {
namespace {

using namespace fdmkit::testing;
namespace as = fdmkit::testing::aerosonde;

TEST(Stability, AerosondeNeutralPointTwoWays) {
  const AircraftModelPtr m = load_aircraft(kSourceDir + "/aircraft/aerosonde.toml");
  const Environment env = flat_environment(as::kG, as::kRho);
  const StabilityReport r = static_stability(*m, env, 25.0, 0.0);
  const double a = r.trim_alpha_rad, c = as::kChord;
  // Normal force CN = CL cos(a) + CD sin(a) of the published model, elevator at zero as the
  // derivatives are taken (the stall blend is ~1e-9 here); CD = k (CL0 + CLa a)^2.
  const double cl = as::kCL0 + as::kCLa * a, cd = as::cd(a, 0.0), cd_alpha = 2.0 * as::kInduced * cl * as::kCLa;
  const double cn_alpha = as::kCLa * std::cos(a) - cl * std::sin(a) + cd_alpha * std::sin(a) + cd * std::cos(a);
  const double x_np = c * as::kCma / cn_alpha;  // where Cm_alpha vanishes; reference point = CG = body origin
  ASSERT_TRUE(r.derivatives.valid);
  EXPECT_NEAR(r.derivatives.cm_alpha, as::kCma, 1e-6);
  EXPECT_NEAR(r.derivatives.cl_alpha, as::kCLa, 1e-6);
  EXPECT_NEAR(r.derivatives.cn_alpha, cn_alpha, 1e-6);
  // The static margin is -dCm/dCL = -Cm_alpha / CL_alpha, the neutral point x_cg - K_n c.
  EXPECT_NEAR(r.derivatives.static_margin, -as::kCma / as::kCLa, 1e-6);
  EXPECT_NEAR(r.derivatives.neutral_point_x_m, c * as::kCma / as::kCLa, 1e-6 * c);
  // Flight test: lines of elevator against CL; their slopes fall linearly with the CG moving aft
  // and vanish where Cm_alpha does (x_np above). CL spans 0.35..0.70 here, so alpha (and
  // CN_alpha) vary a little along each line: agreement to a few thousandths of the chord.
  ASSERT_TRUE(r.flight_test_valid);
  ASSERT_EQ(r.lines.size(), 5u);
  for (const auto& l : r.lines) EXPECT_GE(l.points.size(), 3u);
  EXPECT_NEAR(r.neutral_point_x_m, x_np, 3e-3 * c);
  EXPECT_NEAR(r.static_margin, -x_np / c, 3e-3);
  // Each slope in the small-angle closed form: d(de)/dCL = -Cm_alpha,cg / (CLa Cmde - CLde Cm_alpha,cg)
  // with Cm_alpha,cg = Cma + (x_ref - x_cg) / c CN_alpha (x_ref = 0); it leaves out the thrust's
  // normal component T sin(alpha) and the change of alpha along a line, worth 2-3 %.
  for (const auto& l : r.lines) {
    const double cma_cg = as::kCma - l.cg_x_m / c * cn_alpha;
    const double slope = -cma_cg / (as::kCLa * as::kCmde - as::kCLde * cma_cg);
    EXPECT_NEAR(l.slope_rad_per_cl, slope, 0.03 * std::abs(slope)) << l.cg_x_m;
  }
}

}  // namespace
}  // namespace fdmkit

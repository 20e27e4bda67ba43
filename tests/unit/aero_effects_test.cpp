// Ground effect, stall hysteresis and the flap's stall angle. Oracles: McCormick's factor and the
// lifting-line lift factor by hand, Beard & McLain's blend by hand from the file's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fdmkit/dynamics/aero_effects.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {
namespace {

using units::kDegToRad;
constexpr double kPi = 3.14159265358979323846;

// A plain wing: span 10 m, area 16 m^2 (AR 6.25), CL = 0.3 + 4.6 alpha, polar e = 0.8.
constexpr const char* kWing = R"(
name = "wing"
[mass]
mass_kg = 1000.0
ixx_kgm2 = 1000.0
iyy_kgm2 = 1500.0
izz_kgm2 = 2000.0
cg_m = [0.0, 0.0, 0.0]
[reference]
wing_area_m2 = 16.0
span_m = 10.0
chord_m = 1.6
aero_reference_point_m = [0.0, 0.0, 0.0]
[aero.derivatives]
CL0 = 0.3
CL_alpha_per_rad = 4.6
CL_flap_per_rad = 0.9
CD0 = 0.03
[aero.polar]
oswald_efficiency = 0.8
)";

AircraftModelPtr wing(const std::string& extra) {
  return compile_aircraft(parse_toml_string(std::string(kWing) + extra, "wing.toml"), "wing.toml");
}

double phi_by_hand(double hb) { return (16 * hb) * (16 * hb) / (1 + (16 * hb) * (16 * hb)); }

TEST(GroundEffect, McCormickFactorAtAFewHeights) {
  // (16 h/b)^2 / (1 + (16 h/b)^2) by hand.
  EXPECT_DOUBLE_EQ(mccormick_induced_drag_factor(1.0 / 16.0), 0.5);
  EXPECT_NEAR(mccormick_induced_drag_factor(0.05), 0.64 / 1.64, 1e-15);
  EXPECT_NEAR(mccormick_induced_drag_factor(0.1), 2.56 / 3.56, 1e-15);
  EXPECT_NEAR(mccormick_induced_drag_factor(0.2), 10.24 / 11.24, 1e-15);
  EXPECT_EQ(mccormick_induced_drag_factor(0.0), 0.0);
  EXPECT_EQ(mccormick_induced_drag_factor(-0.1), 0.0);  // below the ground counts as on it
}

// Flying level at h above flat ground at alpha: CL and CD against the closed forms.
TEST(GroundEffect, LiftAndInducedDragOfAModelAtThoseHeights) {
  const AircraftModelPtr m = wing("[aero.ground_effect]\nwing_position_m = [0.0, 0.0, 0.0]\n");
  const double k = 1.0 / (kPi * 0.8 * 6.25), a = 4.6, alpha = 4.0 * kDegToRad, V = 40.0;
  for (double hb : {0.05, 0.1, 0.2, 1.0}) {
    Scenario s;
    s.aircraft = m;
    // Flat ground on a flat Earth: on the ellipsoid the height itself is known only to the
    // spacing of doubles at the Earth's radius (1e-9 m), 1e-10 of h / b, above this test's 1e-12.
    s.env.earth.shape = EarthShape::Flat;
    s.env.earth.rotating = false;
    s.ground_alt_msl = 100.0;
    s.initial.position = {0.0, 0.0, 100.0 + hb * 10.0};
    s.initial.v_EB_N = Vec3(V * std::cos(alpha), 0.0, V * std::sin(alpha));  // level attitude
    s.dt = 0.01;
    s.duration = 1.0;
    Simulation sim(s);
    const Evaluation ev = sim.evaluate_now();
    ASSERT_NEAR(ev.air.alpha, alpha, 1e-12);
    const double phi = phi_by_hand(hb);
    const double lift = 1.0 / (1.0 - (1.0 - phi) * k * a);
    const double cl = (0.3 + a * alpha) * lift;
    EXPECT_NEAR(ev.ground_effect_h_over_b, hb, 1e-12);
    EXPECT_NEAR(ev.ground_effect_drag, phi, 1e-12) << hb;
    EXPECT_NEAR(ev.ground_effect_lift, lift, 1e-12) << hb;
    EXPECT_NEAR(ev.coefficients[int(Coef::CL)], cl, 1e-12) << hb;
    EXPECT_NEAR(ev.coefficients[int(Coef::CD)], 0.03 + phi * k * cl * cl, 1e-12) << hb;
  }
  // One by hand: h/b = 0.1, k a = 4.6 / (pi 0.8 6.25) = 0.292845, phi = 0.719101:
  // lift factor 1 / (1 - 0.280899 x 0.292845) = 1.0896.
  EXPECT_NEAR(ground_effect_factors(m->aero, 10.0, 1.0).lift, 1.0896, 1e-4);
}

TEST(GroundEffect, TheWingPositionAndTheAttitudeSetTheHeight) {
  // Wing 0.5 m above the CG (z = -0.5), 10 deg nose-up: its height is h_cg + 0.5 cos(10 deg).
  const AircraftModelPtr m = wing("[aero.ground_effect]\nwing_position_m = [0.0, 0.0, -0.5]\n");
  Scenario s;
  s.aircraft = m;
  s.initial.position = {0.0, 0.0, 1.0};
  s.initial.attitude_N = {0.0, 10.0 * kDegToRad, 0.0};
  s.initial.v_EB_N = Vec3(30.0, 0.0, 0.0);
  s.dt = 0.01;
  s.duration = 1.0;
  Simulation sim(s);
  EXPECT_NEAR(sim.evaluate_now().ground_effect_h_over_b, (1.0 + 0.5 * std::cos(10.0 * kDegToRad)) / 10.0, 1e-12);
}

TEST(GroundEffect, TablesReplaceTheClosedForms) {
  const AircraftModelPtr m = wing(
      "[aero.ground_effect]\nheight_over_span = [0.0, 0.5]\nlift_factor = [1.2, 1.0]\n"
      "induced_drag_factor = [0.4, 1.0]\n");
  const GroundEffectFactors f = ground_effect_factors(m->aero, 10.0, 1.0);  // h/b = 0.1
  EXPECT_NEAR(f.lift, 1.2 - 0.2 * 0.1 / 0.5, 1e-15);
  EXPECT_NEAR(f.drag, 0.4 + 0.6 * 0.1 / 0.5, 1e-15);
}

// The blend of docs/aircraft-format.md by hand: CL = (1 - s) CL_att + s 2 sin^2 a cos a.
double blended_cl(double cl_att, double alpha, double M, double a0) {
  const double e1 = std::exp(-M * (alpha - a0)), e2 = std::exp(M * (alpha + a0));
  const double s = (1 + e1 + e2) / ((1 + e1) * (1 + e2));
  return (1 - s) * cl_att + s * 2 * std::sin(alpha) * std::sin(alpha) * std::cos(alpha);
}

// Quasi-static alpha sweep: at each alpha the memory integrates for 2 s (Euler, 0.5 ms: 40 time
// constants of 0.05 s, so it is within e^-40 of its target), then CL is evaluated with it.
struct Sweep {
  const AircraftModel& m;
  double memory = 0.0;
  double cl_at(double alpha, double flap = 0.0) {
    Evaluation ev;
    ev.air.tas = 40.0;
    ev.air.alpha = alpha;
    ev.air.qbar = 0.5 * 1.225 * 40.0 * 40.0;
    ev.air.v_AB_B = 40.0 * Vec3(std::cos(alpha), 0.0, std::sin(alpha));
    ev.surfaces[Control::Flap] = flap;
    State x(m.layout);
    StateDerivative xdot(m.layout);
    if (m.layout.aero_memory < 0) {  // no hysteresis band: the model has no memory state at all
      ev.aero_memory = 0.0;
      Workspace ws;
      aero_wrench(m, ev.air, 0.0, 1.225, 0.0, ev.surfaces, ws, ev);
      return ev.coefficients[int(Coef::CL)];
    }
    const auto k = static_cast<std::size_t>(m.layout.aero_memory);
    for (int i = 0; i < 4000; ++i) {
      x.x[k] = memory;
      aero_memory_rates(m, x, ev, xdot);
      memory += 0.5e-3 * xdot.x[k];
    }
    ev.aero_memory = memory;
    Workspace ws;
    aero_wrench(m, ev.air, 0.0, 1.225, 0.0, ev.surfaces, ws, ev);
    return ev.coefficients[int(Coef::CL)];
  }
};

TEST(StallHysteresis, LiftOnTheWayUpAndDownDiffersByTheBand) {
  // alpha0 = 15 deg, band 4 deg, M = 30, tau 0.05 s: up to 20 deg and back.
  const AircraftModelPtr m = wing(
      "[aero.stall]\nblend_rate_per_rad = 30.0\nalpha0_deg = 15.0\nhysteresis_deg = 4.0\n"
      "hysteresis_time_constant_s = 0.05\n");
  Sweep sw{*m};
  const double M = 30.0, a0 = 15.0 * kDegToRad, band = 4.0 * kDegToRad;
  const auto att = [](double a) { return 0.3 + 4.6 * a; };
  double up_13 = 0, down_13 = 0;
  for (double deg : {5.0, 10.0, 13.0, 14.5}) {
    const double a = deg * kDegToRad, cl = sw.cl_at(a);
    if (deg == 13.0) up_13 = cl;
    EXPECT_NEAR(cl, blended_cl(att(a), a, M, a0), 1e-12) << deg;  // attached branch
    EXPECT_EQ(sw.memory, 0.0);
  }
  sw.cl_at(20.0 * kDegToRad);
  EXPECT_NEAR(sw.memory, 1.0, 1e-12);  // separated
  for (double deg : {16.0, 13.0, 11.5}) {
    const double a = deg * kDegToRad, cl = sw.cl_at(a);
    if (deg == 13.0) down_13 = cl;
    EXPECT_NEAR(sw.memory, 1.0, 1e-12) << deg;  // still separated above 15 - 4 = 11 deg
    EXPECT_NEAR(cl, blended_cl(att(a), a, M, a0 - band), 1e-12) << deg;
  }
  // At 13 deg by hand: CL_att = 0.3 + 4.6 x 0.2269 = 1.344, flat plate 0.099; going up sigma =
  // 1 / (1 + e^(30 x 2 deg)) = 0.26 (CL 1.02), coming down sigma = 0.74 (CL 0.42).
  EXPECT_NEAR(up_13, blended_cl(att(13 * kDegToRad), 13 * kDegToRad, M, a0), 1e-12);
  EXPECT_GT(up_13 - down_13, 0.3);
  // Below the reattachment angle the memory returns to 0 and the attached curve with it.
  const double cl_10 = sw.cl_at(10.0 * kDegToRad);
  EXPECT_NEAR(sw.memory, 0.0, 1e-12);
  EXPECT_NEAR(cl_10, blended_cl(att(10 * kDegToRad), 10 * kDegToRad, M, a0), 1e-12);
}

TEST(StallHysteresis, WithoutABandTheMemoryStaysZero) {
  const AircraftModelPtr m = wing("[aero.stall]\nblend_rate_per_rad = 30.0\nalpha0_deg = 15.0\n");
  EXPECT_EQ(m->layout.aero_memory, -1);  // no band: no memory state in the layout
  Sweep sw{*m};
  sw.cl_at(25.0 * kDegToRad);
  EXPECT_EQ(sw.memory, 0.0);
}

TEST(FlapStall, TheCutOffMovesWithTheFlapAndTheFlapLiftAdds) {
  // alpha0 16 deg clean, 13 deg at 30 deg of flap: at 20 deg of flap 14 deg by interpolation.
  const AircraftModelPtr m = wing(
      "[aero.stall]\nblend_rate_per_rad = 30.0\nflap_breakpoints_deg = [0.0, 30.0]\n"
      "alpha0_by_flap_deg = [16.0, 13.0]\n");
  EXPECT_NEAR(stall_alpha0(m->aero, 20.0 * kDegToRad), 14.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(stall_alpha0(m->aero, 40.0 * kDegToRad), 13.0 * kDegToRad, 1e-15);  // held
  // A CL table over alpha and flap is part of the attached curve, blended with the cut-off.
  const AircraftModelPtr t = compile_aircraft(
      parse_toml_string(std::string(kWing).substr(0, std::string(kWing).find("[aero.derivatives]")) +
                            "[[aero.table]]\ncoefficient = \"CL\"\ninputs = [\"alpha_deg\", \"flap_deg\"]\n"
                            "alpha_deg = [0.0, 20.0]\nflap_deg = [0.0, 30.0]\nvalues = [[0.3, 0.6], [1.9, 2.2]]\n"
                            "[aero.stall]\nblend_rate_per_rad = 30.0\nflap_breakpoints_deg = [0.0, 30.0]\n"
                            "alpha0_by_flap_deg = [16.0, 13.0]\n",
                        "table.toml"),
      "table.toml");
  Sweep st{*t};
  const double a12 = 12.0 * kDegToRad, f15 = 15.0 * kDegToRad;
  // Bilinear by hand at 12 deg, 15 deg of flap: 0.3 + 1.6 x 12/20 + 0.3 x 15/30 = 1.41.
  EXPECT_NEAR(st.cl_at(a12, f15), blended_cl(1.41, a12, 30.0, 14.5 * kDegToRad), 1e-12);
  Sweep sw{*m};
  const double flap = 20.0 * kDegToRad;
  for (double deg : {5.0, 12.0, 14.0, 18.0}) {
    const double a = deg * kDegToRad;
    // CL_flap adds outside the blend (docs); a CL table of alpha and flap would be blended.
    EXPECT_NEAR(sw.cl_at(a, flap), blended_cl(0.3 + 4.6 * a, a, 30.0, 14.0 * kDegToRad) + 0.9 * flap, 1e-12) << deg;
  }
}

}  // namespace
}  // namespace fdmkit

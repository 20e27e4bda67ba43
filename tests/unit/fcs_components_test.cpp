// FCS components other than the filters against hand-worked cases and closed forms: gains,
// summer, switch and distributor logic tables, actuator rate limit, hysteresis and deadband,
// sensor quantisation, lag, drift and noise, kinematic traverse times, angle wrap, waypoints
// against the great circle and the ellipsoid, delays, clipping. The semantics are JSBSim's
// (src/models/flight_control/FG*.cpp); the expected numbers are worked out in the comments.
#include <gtest/gtest.h>

#include <cmath>

#include "fdmkit/env/geodesic_inverse.hpp"
#include "support/fcs_builder.hpp"

namespace fdmkit {
namespace {

using test::FcsBuilder;
constexpr double kDeg = M_PI / 180.0;

TEST(FcsGains, PureScheduledAerosurfaceAndSummer) {
  FcsBuilder b;
  const int x = b.signal("x", 0.5);
  const int q = b.signal("q", 15.0);
  const int g = b.add(FcsKind::Gain, "g", {{x, true}});
  b.at(g).gain = b.number(4.0);
  const int sg = b.add(FcsKind::ScheduledGain, "sg", {{x, false}});
  {
    DaveProgram::TableFn t;
    DaveProgram::TableFn::Dim d;
    d.slot = q;
    d.breakpoints = {10.0, 20.0};
    t.dims.push_back(d);
    t.values = {1.0, 3.0};
    b.at(sg).table = t;
  }
  const int as = b.add(FcsKind::AerosurfaceScale, "as", {{x, false}});
  b.at(as).domain_min = -1.0;
  b.at(as).domain_max = 1.0;
  b.at(as).range_min = -0.35;
  b.at(as).range_max = 0.3;
  const int sum = b.add(FcsKind::Summer, "sum", {{x, false}, {q, true}, {x, false}});
  b.at(sum).bias = 0.25;
  b.done(0.01);
  b.run();
  EXPECT_DOUBLE_EQ(b.out(g), -2.0);             // 4 * -0.5
  EXPECT_DOUBLE_EQ(b.out(sg), 0.5 * 2.0);       // the table at 15: 2
  EXPECT_DOUBLE_EQ(b.out(as), 0.5 * 0.3);       // zero centred: positive half maps to range_max
  EXPECT_DOUBLE_EQ(b.out(sum), 0.5 - 15.0 + 0.5 + 0.25);
  b[x] = -0.5;
  b[q] = 40.0;                                   // beyond the table: held at its end
  b.run();
  EXPECT_DOUBLE_EQ(b.out(sg), -0.5 * 3.0);
  EXPECT_DOUBLE_EQ(b.out(as), -0.5 / -1.0 * -0.35);
  b.at(as).zero_centered = false;                // linear map from domain to range
  b[x] = 0.0;
  b.run();
  EXPECT_NEAR(b.out(as), -0.35 + 0.5 * 0.65, 1e-15);
}

TEST(FcsSwitch, OrderedTestsWithNestedAndOrGroupsAndADefault) {
  FcsBuilder b;
  const int a = b.signal("a"), c = b.signal("c"), v = b.signal("v", 7.0);
  const int sw = b.add(FcsKind::Switch, "sw");
  FcsComponent& k = b.at(sw);
  const int one = b.number(1.0), zero = b.number(0.0);
  // test 1: a == 1 AND (c > 0 OR c < -5)  -> -v (a negated property)
  k.conditions.push_back({false, false, {}, a, FcsCompare::Eq, one});    // 0
  k.conditions.push_back({false, false, {}, c, FcsCompare::Gt, zero});   // 1
  k.conditions.push_back({false, false, {}, c, FcsCompare::Lt, b.number(-5.0)});  // 2
  k.conditions.push_back({true, true, {1, 2}});                          // 3: OR
  k.conditions.push_back({true, false, {0, 3}});                         // 4: AND
  // test 2: a >= 1 -> 2
  k.conditions.push_back({false, false, {}, a, FcsCompare::Ge, one});    // 5
  b.at(sw).tests = {{4, {v, true}}, {5, {b.number(2.0), false}}};
  b.at(sw).default_value = {b.number(-1.0), false};
  b.done(0.01);
  struct Row {
    double a, c, out;
  };
  const Row table[] = {{1, 1, -7}, {1, -6, -7}, {1, -2, 2}, {2, 1, 2}, {0, 1, -1}, {0, -6, -1}};
  for (const Row& r : table) {
    b[a] = r.a;
    b[c] = r.c;
    b.run();
    EXPECT_EQ(b.out(sw), r.out) << r.a << " " << r.c;
  }
}

TEST(FcsDistributor, InclusiveRunsEveryPassingCaseExclusiveOnlyTheFirst) {
  for (bool exclusive : {false, true}) {
    FcsBuilder b;
    const int a = b.signal("a", 5.0), p = b.signal("p"), r = b.signal("r"), w = b.signal("w", 3.0);
    const int d = b.add(FcsKind::Distributor, "d");
    FcsComponent& k = b.at(d);
    k.exclusive = exclusive;
    k.conditions.push_back({false, false, {}, a, FcsCompare::Gt, b.number(1.0)});
    k.conditions.push_back({false, false, {}, a, FcsCompare::Gt, b.number(2.0)});
    k.cases.push_back({0, {{p, {b.number(10.0), false}}}});
    k.cases.push_back({1, {{p, {b.number(20.0), false}}, {r, {w, true}}}});
    k.cases.push_back({-1, {{w, {b.number(4.0), false}}}});  // no test: always
    b.done(0.01);
    b.run();
    EXPECT_EQ(b[p], exclusive ? 10.0 : 20.0);
    EXPECT_EQ(b[r], exclusive ? 0.0 : -3.0);
    EXPECT_EQ(b[w], 4.0);
  }
}

// --- actuator ---

struct ActuatorRig {
  FcsBuilder b;
  int x, act, stuck, zero, hard, sat;
  ActuatorRig() {
    x = b.signal("x");
    stuck = b.signal("stuck");
    zero = b.signal("zero");
    hard = b.signal("hard");
    sat = b.signal("sat");
    act = b.add(FcsKind::Actuator, "act", {{x, false}});
    FcsComponent& a = b.at(act);
    a.fail_stuck = stuck;
    a.fail_zero = zero;
    a.fail_hardover = hard;
    a.saturated_output = sat;
  }
  double step(double in) {
    b[x] = in;
    b.run();
    return b.out(act);
  }
};

TEST(FcsActuator, RateLimitsIncreasingAndDecreasingSeparately) {
  ActuatorRig r;
  r.b.at(r.act).rate_limit_incr = r.b.number(2.0);
  r.b.at(r.act).rate_limit_decr = r.b.number(5.0);
  r.b.done(0.1);
  EXPECT_DOUBLE_EQ(r.step(0.0), 0.0);  // first frame: passes its input (FGActuator initialised)
  EXPECT_NEAR(r.step(1.0), 0.2, 1e-15);
  EXPECT_NEAR(r.step(1.0), 0.4, 1e-15);
  EXPECT_NEAR(r.step(-1.0), -0.1, 1e-15);  // 5/s down
  EXPECT_NEAR(r.step(-1.0), -0.6, 1e-15);
  EXPECT_NEAR(r.step(-0.65), -0.65, 1e-15);  // within the limit
}

TEST(FcsActuator, HysteresisDeadbandBiasAndClip) {
  ActuatorRig r;
  FcsComponent& a = r.b.at(r.act);
  a.hysteresis_width = 0.2;
  r.b.done(0.01);
  EXPECT_DOUBLE_EQ(r.step(0.0), 0.0);
  EXPECT_DOUBLE_EQ(r.step(0.5), 0.4);    // up: max(prev, in - 0.1)
  EXPECT_DOUBLE_EQ(r.step(0.45), 0.4);   // within the band: holds
  EXPECT_DOUBLE_EQ(r.step(0.2), 0.3);    // down: min(prev, in + 0.1)

  ActuatorRig d;
  d.b.at(d.act).deadband_width = 0.2;
  d.b.at(d.act).bias = 0.01;
  d.b.at(d.act).clip_min = d.b.number(-0.15);
  d.b.at(d.act).clip_max = d.b.number(0.3);
  d.b.done(0.01);
  EXPECT_DOUBLE_EQ(d.step(0.25), 0.16);   // 0.25 - 0.1 + 0.01
  EXPECT_DOUBLE_EQ(d.step(0.05), 0.01);   // inside the band: 0, plus the bias
  EXPECT_DOUBLE_EQ(d.step(-0.3), -0.15);  // -0.2 + 0.01, clipped
  EXPECT_EQ(d.b[d.sat], 1.0);
  EXPECT_DOUBLE_EQ(d.step(0.1), 0.01);
  EXPECT_EQ(d.b[d.sat], 0.0);
}

TEST(FcsActuator, LagIsTheTustinLagAfterTheFirstFrameAndFailuresOverrideIt) {
  ActuatorRig r;
  r.b.at(r.act).lag = r.b.number(10.0);
  r.b.at(r.act).clip_min = r.b.number(-0.5);
  r.b.at(r.act).clip_max = r.b.number(0.5);
  r.b.done(0.01);
  EXPECT_DOUBLE_EQ(r.step(0.0), 0.0);
  // y = ca (u + u_prev) + cb y_prev with ca = 0.1/2.1, cb = 1.9/2.1 (c1 = 10, dt = 0.01).
  const double ca = 0.1 / 2.1, cb = 1.9 / 2.1;
  const double y1 = r.step(0.3);
  EXPECT_NEAR(y1, ca * 0.3, 1e-15);
  const double y2 = r.step(0.3);
  EXPECT_NEAR(y2, ca * 0.6 + cb * y1, 1e-15);
  r.b[r.stuck] = 1.0;
  EXPECT_DOUBLE_EQ(r.step(0.0), y2);  // stuck where it was
  r.b[r.stuck] = 0.0;
  r.b[r.hard] = 1.0;
  r.b.at(r.act).lag = -1;
  EXPECT_DOUBLE_EQ(r.step(-0.01), -0.5);  // hardover: to the clip limit of the input's sign
  r.b[r.hard] = 0.0;
  r.b[r.zero] = 1.0;
  EXPECT_DOUBLE_EQ(r.step(0.4), 0.0);
}

// --- sensor ---

TEST(FcsSensor, QuantisationToBitsOverItsRange) {
  FcsBuilder b;
  const int x = b.signal("x");
  const int sn = b.add(FcsKind::Sensor, "sn", {{x, false}});
  b.at(sn).bits = 3;  // 8 divisions of [0, 8]: granularity 1
  b.at(sn).quant_min = 0.0;
  b.at(sn).quant_max = 8.0;
  b.at(sn).gain_value = 0.0;
  b.at(sn).quantized_output = b.signal("count");
  b.done(0.01);
  const double in[] = {2.7, 9.0, -1.0, 7.999, 3.0};
  const double want[] = {2.0, 8.0, 0.0, 7.0, 3.0};
  for (int k = 0; k < 5; ++k) {
    b[x] = in[k];
    b.run();
    EXPECT_EQ(b.out(sn), want[k]) << in[k];
  }
  EXPECT_EQ(b.s[static_cast<std::size_t>(b.at(sn).quantized_output)], 3.0);
}

TEST(FcsSensor, LagGainBiasAndDriftInJSBSimsOrder) {
  FcsBuilder b;
  const int x = b.signal("x", 1.0);
  const int sn = b.add(FcsKind::Sensor, "sn", {{x, false}});
  b.at(sn).sensor_lag = 5.0;
  b.at(sn).drift_rate = 0.1;
  b.at(sn).gain_value = 2.0;
  b.at(sn).bias = 0.5;
  b.done(0.02);
  // Lag from rest (no first-frame pass-through in a sensor), then + drift, * gain, + bias.
  const double ca = 0.1 / 2.1, cb = 1.9 / 2.1;
  double y = 0.0, uprev = 0.0;
  for (int k = 1; k <= 50; ++k) {
    b.run();
    y = ca * (1.0 + uprev) + cb * y;
    uprev = 1.0;
    EXPECT_NEAR(b.out(sn), (y + 0.1 * 0.02 * k) * 2.0 + 0.5, 1e-13) << k;
  }
}

TEST(FcsSensor, NoiseIsBoundedCentredAndRepeatsBitForBit) {
  auto run = [](bool gaussian) {
    FcsBuilder b;
    const int x = b.signal("x", 10.0);
    const int sn = b.add(FcsKind::Sensor, "sn", {{x, false}});
    b.at(sn).noise = 0.5;
    b.at(sn).noise_type = FcsNoise::Absolute;
    b.at(sn).noise_gaussian = gaussian;
    b.f.seed = 42;
    b.done(0.01);
    std::vector<double> y;
    for (int k = 0; k < 20000; ++k) {
      b.run();
      y.push_back(b.out(sn) - 10.0);
    }
    return y;
  };
  for (bool gaussian : {false, true}) {
    const auto y = run(gaussian);
    EXPECT_EQ(y, run(gaussian));
    double mean = 0, var = 0, lo = 1e9, hi = -1e9;
    for (double v : y) {
      mean += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    mean /= y.size();
    for (double v : y) var += (v - mean) * (v - mean);
    var /= y.size();
    // Uniform on [-0.5, 0.5): variance 1/12; Gaussian of sigma 0.5: 0.25. 20000 draws: the mean's
    // standard error is below 0.004, the variance's below 2 %.
    EXPECT_NEAR(mean, 0.0, 0.015);
    EXPECT_NEAR(var, gaussian ? 0.25 : 1.0 / 12.0, gaussian ? 0.015 : 0.005);
    if (!gaussian) {
      EXPECT_GE(lo, -0.5);
      EXPECT_LT(hi, 0.5);
    }
  }
}

// --- kinematic, deadband, angle, clip, delay ---

TEST(FcsKinematic, TraversesEachSegmentInItsTransitionTime) {
  // Detents 0, 10, 30 reached in 2 s and 4 s more: full travel (input 1, scaled by 30) in 6 s.
  FcsBuilder b;
  const int x = b.signal("x", 1.0);
  const int k = b.add(FcsKind::Kinematic, "flaps", {{x, false}});
  b.at(k).detents = {0.0, 10.0, 30.0};
  b.at(k).transition_times_s = {0.0, 2.0, 4.0};
  b.done(0.01);
  for (int i = 0; i < 100; ++i) b.run();
  EXPECT_NEAR(b.out(k), 5.0, 1e-9);    // 1 s at 5 /s
  for (int i = 0; i < 150; ++i) b.run();
  EXPECT_NEAR(b.out(k), 12.5, 1e-9);   // 2 s to 10, then 0.5 s at 5 /s
  for (int i = 0; i < 349; ++i) b.run();
  EXPECT_NEAR(b.out(k), 30.0 - 0.05, 1e-9);
  b.run();
  EXPECT_NEAR(b.out(k), 30.0, 1e-9);   // at 6 s
  b[x] = 1.0 / 3.0;                    // back to the 10 detent: 4 s
  for (int i = 0; i < 200; ++i) b.run();
  EXPECT_NEAR(b.out(k), 20.0, 1e-9);
  for (int i = 0; i < 300; ++i) b.run();
  EXPECT_NEAR(b.out(k), 10.0, 1e-9);
}

TEST(FcsDeadband, WidthAndGain) {
  FcsBuilder b;
  const int x = b.signal("x");
  const int d = b.add(FcsKind::Deadband, "d", {{x, false}});
  b.at(d).width = b.number(2.0);
  b.at(d).gain_value = 3.0;
  b.done(0.01);
  const double in[] = {0.5, 1.5, -4.0};
  const double want[] = {0.0, 1.5, -9.0};
  for (int k = 0; k < 3; ++k) {
    b[x] = in[k];
    b.run();
    EXPECT_DOUBLE_EQ(b.out(d), want[k]);
  }
}

TEST(FcsAngle, ShortestSignedDifferenceAcrossTheWrap) {
  FcsBuilder b;
  const int src = b.signal("src"), tgt = b.signal("tgt");
  const int a = b.add(FcsKind::Angle, "a");
  b.at(a).source = src;
  b.at(a).target = tgt;
  b.at(a).source_unit = b.at(a).target_unit = kDeg;
  b.at(a).output_unit = 1.0 / kDeg;
  b.done(0.01);
  const double rows[][3] = {{350, 10, 20}, {10, 350, -20}, {90, 45, -45}, {-170, 170, -20}, {0, 179, 179}};
  for (const auto& r : rows) {
    b[src] = r[0];
    b[tgt] = r[1];
    b.run();
    EXPECT_NEAR(b.out(a), r[2], 1e-9) << r[0] << " -> " << r[1];
  }
}

TEST(FcsClip, PlainAndCyclic) {
  FcsBuilder b;
  const int x = b.signal("x", 190.0);
  const int g = b.add(FcsKind::Gain, "g", {{x, false}});
  b.at(g).clip_min = b.number(-180.0);
  b.at(g).clip_max = b.number(180.0);
  b.at(g).clip_cyclic = true;
  const int h = b.add(FcsKind::Gain, "h", {{x, false}});
  b.at(h).clip_min = b.number(-1.0);
  b.at(h).clip_max = b.signal("limit", 2.0);  // a limit from a signal
  b.at(h).extra_outputs = {b.signal("copy")};
  b.done(0.01);
  b.run();
  EXPECT_DOUBLE_EQ(b.out(g), -170.0);
  EXPECT_DOUBLE_EQ(b.out(h), 2.0);
  EXPECT_DOUBLE_EQ(b.s.back(), 2.0);
  b[x] = -545.0;
  b.run();
  EXPECT_DOUBLE_EQ(b.out(g), 175.0);
}

// JSBSim's <delay> of N (FGFCSComponent::Delay) is a ring of N values written, then read one
// place on: the output is the value computed N - 1 frames before (a delay of 1 changes nothing;
// the FCS's outputs reach the simulation one frame later in any case).
TEST(FcsDelay, ASwitchAndASensorDelayByNMinusOneFramesAsJSBSims) {
  FcsBuilder b;
  const int x = b.signal("x");
  const int sw = b.add(FcsKind::Switch, "sw");
  b.at(sw).default_value = {x, false};
  b.at(sw).delay_frames = 3;
  const int sn = b.add(FcsKind::Sensor, "sn", {{x, false}});
  b.at(sn).delay_frames = 5;
  b.at(sn).gain_value = 0.0;
  b.done(0.01);
  for (int k = 0; k < 20; ++k) {
    b[x] = k + 1.0;
    b.run();
    EXPECT_EQ(b.out(sw), k >= 2 ? k - 2 + 1.0 : 0.0) << k;
    EXPECT_EQ(b.out(sn), k >= 4 ? k - 4 + 1.0 : 0.0) << k;
  }
}

// --- waypoints ---

TEST(FcsWaypoint, HeadingAndDistanceOnTheSphereAreTheGreatCircle) {
  FcsBuilder b;
  const int slat = b.signal("slat"), slon = b.signal("slon"), tlat = b.signal("tlat"), tlon = b.signal("tlon");
  auto wire = [&](int k) {
    FcsComponent& c = b.at(k);
    c.source_lat = slat;
    c.source_lon = slon;
    c.target_lat = tlat;
    c.target_lon = tlon;
    c.source_unit = c.source_lon_unit = c.target_unit = c.target_lon_unit = kDeg;
    c.spherical = true;
    c.sphere_radius_m = 6371000.0;
  };
  const int h = b.add(FcsKind::WaypointHeading, "h");
  wire(h);
  b.at(h).output_unit = 1.0 / kDeg;
  const int d = b.add(FcsKind::WaypointDistance, "d");
  wire(d);
  b.done(0.01);
  // From (0, 0) to (0, 1 deg): due east, R * 1 deg. To (1, 0): due north.
  b[tlon] = 1.0;
  b.run();
  EXPECT_NEAR(b.out(h), 90.0, 1e-9);
  EXPECT_NEAR(b.out(d), 6371000.0 * kDeg, 1e-6);
  b[tlon] = 0.0;
  b[tlat] = 1.0;
  b.run();
  EXPECT_NEAR(b.out(h), 0.0, 1e-9);
  // From (60 N, 0) to (60 N, 90 E): the great circle's initial course by Napier's rules,
  // tan(C) = sin(dlon) / (cos(lat) tan(lat) - sin(lat) cos(dlon)) = 1 / (cos 60 tan 60) = 1/sin 60,
  // and the central angle cos(c) = sin^2 60 + cos^2 60 cos 90 = 0.75.
  b[slat] = 60.0;
  b[tlat] = 60.0;
  b[tlon] = 90.0;
  b.run();
  EXPECT_NEAR(b.out(h), std::atan(1.0 / std::sin(60 * kDeg)) / kDeg, 1e-9);
  EXPECT_NEAR(b.out(d), 6371000.0 * std::acos(0.75), 1e-5);
}

TEST(FcsWaypoint, OnWgs84TheDistanceIsTheEllipsoidsMeridianAndEquatorArcs) {
  // Along the equator a geodesic (short of the antipode) is the equator: a * dlon. Along a
  // meridian it is the meridian arc, the integral of M(phi) = a (1 - e2) / (1 - e2 sin^2)^1.5,
  // here by Simpson's rule on 2000 intervals (error far below a millimetre).
  const Ellipsoid e = kWgs84;
  EXPECT_NEAR(geodesic_inverse(0, 0, 0, 10 * kDeg, e).distance_m, e.a * 10 * kDeg, 1e-6);
  EXPECT_NEAR(geodesic_inverse(0, 0, 0, 10 * kDeg, e).azimuth_rad, M_PI / 2, 1e-12);
  const double phi = 45 * kDeg;
  const int n = 2000;
  double arc = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double p = phi * i / n;
    const double m = e.a * (1 - e.e2()) / std::pow(1 - e.e2() * std::sin(p) * std::sin(p), 1.5);
    arc += m * ((i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2));
  }
  arc *= phi / n / 3.0;
  const GeodesicInverse g = geodesic_inverse(0, 0.3, phi, 0.3, e);
  EXPECT_NEAR(g.distance_m, arc, 1e-3);
  EXPECT_NEAR(g.azimuth_rad, 0.0, 1e-12);
  // Through the component: radians in, metres out (unit 1), default WGS-84.
  FcsBuilder b;
  const int slat = b.signal("slat"), slon = b.signal("slon", 0.3), tlat = b.signal("tlat", phi), tlon = b.signal("tlon", 0.3);
  const int d = b.add(FcsKind::WaypointDistance, "d");
  b.at(d).source_lat = slat;
  b.at(d).source_lon = slon;
  b.at(d).target_lat = tlat;
  b.at(d).target_lon = tlon;
  b.done(0.01);
  b.run();
  EXPECT_NEAR(b.out(d), arc, 1e-3);
}

TEST(FcsRun, ARestoredStateContinuesIdentically) {
  FcsBuilder b;
  const int x = b.signal("x", 1.0);
  const int l = b.add(FcsKind::Lag, "l", {{x, false}});
  b.at(l).c[0] = b.number(3.0);
  const int sn = b.add(FcsKind::Sensor, "sn", {{b.at(l).output, false}});
  b.at(sn).noise = 0.1;
  b.at(sn).noise_type = FcsNoise::Percent;
  b.at(sn).noise_gaussian = true;
  b.done(0.01);
  for (int k = 0; k < 50; ++k) b.run();
  const auto s0 = b.s, st0 = b.st;
  const auto step0 = b.step;
  for (int k = 0; k < 50; ++k) b.run();
  const double first = b.out(sn);
  b.s = s0;
  b.st = st0;
  b.step = step0;
  for (int k = 0; k < 50; ++k) b.run();
  EXPECT_EQ(b.out(sn), first);
}

}  // namespace
}  // namespace fdmkit

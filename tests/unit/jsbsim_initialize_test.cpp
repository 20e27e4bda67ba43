// JSBSim <initialize> files: the state each element gives, against the definitions of the angles
// and winds (closed form) and against the state JSBSim itself started from (the first row of its
// own results, ../shared/reference/jsbsim/out).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fdmkit/io/error.hpp"
#include "fdmkit/io/jsbsim_initialize.hpp"
#include "support/csv_table.hpp"

namespace fdmkit {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0, kKt = 1852.0 / 3600.0, kFt = 0.3048;

std::string write_init(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / "fdmkit_jsbsim_init";
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".xml");
  std::ofstream(p) << "<?xml version=\"1.0\"?>\n<initialize name=\"" << name << "\">\n" << body << "</initialize>\n";
  return p.string();
}

EarthModel wgs84() {
  EarthModel e;
  e.shape = EarthShape::Ellipsoid;
  return e;
}

JsbsimInitialize load(const std::string& name, const std::string& body) {
  return load_jsbsim_initialize(write_init(name, body), wgs84(), 0.0);
}

// The air's velocity relative to the aircraft, body axes: ground velocity minus the wind.
Vec3 air_B(const JsbsimInitialize& i) {
  const Mat3 R_NB = quat_from_euler(i.initial.attitude_N).toRotationMatrix();
  return R_NB.transpose() * (i.initial.v_EB_N - i.wind_N_mps);
}

TEST(JsbsimInitialize, TrueAirspeedAlphaAndFlightPathAngleAsDefinedWithABankAngle) {
  // alpha is atan(w/u) of the body airspeed, gamma the climb angle of the velocity, phi kept.
  const auto i = load("banked", "<vt unit=\"KTS\"> 150 </vt> <phi unit=\"DEG\"> 30 </phi> <psi unit=\"DEG\"> 40 </psi>\n"
                                "<gamma unit=\"DEG\"> 3 </gamma> <alpha unit=\"DEG\"> 5 </alpha> <altitude unit=\"FT\"> 5000 </altitude>\n");
  const Vec3 a = air_B(i);
  EXPECT_NEAR(a.norm(), 150.0 * kKt, 1e-9);
  EXPECT_NEAR(std::atan2(a.z(), a.x()), 5.0 * kDeg, 1e-9);
  const Vec3 v = i.initial.v_EB_N;
  EXPECT_NEAR(std::asin(-v.z() / v.norm()), 3.0 * kDeg, 1e-9);
  EXPECT_NEAR(i.initial.attitude_N.phi, 30.0 * kDeg, 1e-12);
  EXPECT_NEAR(i.initial.attitude_N.psi, 40.0 * kDeg, 1e-12);
  EXPECT_NEAR(i.initial.position.alt, 5000.0 * kFt, 1e-9);
  EXPECT_TRUE(i.wind_N_mps.isZero());
  // Wings level, no sideslip: theta = alpha + gamma exactly.
  const auto l = load("level", "<vt> 100 </vt> <gamma> 2 </gamma> <alpha> 4 </alpha>\n");
  EXPECT_NEAR(l.initial.attitude_N.theta, 6.0 * kDeg, 1e-12);
  EXPECT_NEAR(air_B(l).y(), 0.0, 1e-12);
}

TEST(JsbsimInitialize, SideslipTurnsTheHeadingAndKeepsTheFlightPath) {
  // beta keeps the airspeed vector (course and climb) and alpha: the nose turns by beta.
  const auto i = load("beta", "<vt unit=\"KTS\"> 200 </vt> <psi unit=\"DEG\"> 90 </psi> <alpha unit=\"DEG\"> 4 </alpha>\n"
                              "<beta unit=\"DEG\"> 6 </beta>\n");
  const Vec3 a = air_B(i);
  EXPECT_NEAR(std::asin(a.y() / a.norm()), 6.0 * kDeg, 1e-9);
  EXPECT_NEAR(std::atan2(a.z(), a.x()), 4.0 * kDeg, 1e-9);
  const Vec3 v = i.initial.v_EB_N;
  EXPECT_NEAR(std::atan2(v.y(), v.x()), 90.0 * kDeg, 1e-9);  // the course is unchanged
  EXPECT_NEAR(v.z(), 0.0, 1e-9);
}

TEST(JsbsimInitialize, WindsKeepTheGroundVelocityAndChangeTheAirspeed) {
  // At rest, heading east, a 10 kt head wind: the air meets the nose at 10 kt.
  const auto h = load("head", "<psi unit=\"DEG\"> 90 </psi> <ubody> 0 </ubody> <hwind unit=\"KTS\"> 10 </hwind>\n");
  EXPECT_NEAR(h.initial.v_EB_N.norm(), 0.0, 1e-12);
  EXPECT_NEAR(air_B(h).x(), 10.0 * kKt, 1e-9);
  EXPECT_NEAR(air_B(h).y(), 0.0, 1e-9);
  // A cross wind moves the air towards the right wing: it blows from the left.
  const auto x = load("cross", "<psi unit=\"DEG\"> 0 </psi> <xwind unit=\"KTS\"> 8 </xwind>\n");
  EXPECT_NEAR(x.wind_N_mps.y(), 8.0 * kKt, 1e-9);
  EXPECT_NEAR(x.wind_N_mps.x(), 0.0, 1e-9);
  // vwind and winddir: the wind's speed, then the direction its vector points (JSBSim's IC).
  const auto w = load("dir", "<ubody unit=\"FT/SEC\"> 100 </ubody> <vwind unit=\"KTS\"> 20 </vwind>\n"
                             "<winddir unit=\"DEG\"> 90 </winddir>\n");
  EXPECT_NEAR(w.initial.v_EB_N.x(), 100.0 * kFt, 1e-9);  // ground velocity untouched
  EXPECT_NEAR(w.wind_N_mps.x(), 0.0, 1e-9);
  EXPECT_NEAR(w.wind_N_mps.y(), 20.0 * kKt, 1e-9);
}

TEST(JsbsimInitialize, RunningEnginesElevationAndTrimRequest) {
  const auto i = load("run", "<elevation unit=\"FT\"> 1000 </elevation> <altitude unit=\"FT\"> 50 </altitude>\n"
                             "<running> 0 </running> <running> 1 </running> <trim> Full </trim>\n");
  EXPECT_NEAR(i.terrain_alt_m, 1000.0 * kFt, 1e-9);
  EXPECT_NEAR(i.initial.position.alt, 1050.0 * kFt, 1e-9);  // altitude is above the ground
  ASSERT_EQ(i.running.size(), 2u);
  EXPECT_EQ(i.running[0], 0);
  EXPECT_EQ(i.running[1], 1);
  EXPECT_EQ(i.trim, "full");
  EXPECT_EQ(load("all", "<running> -1 </running>\n").running.at(0), -1);
}

TEST(JsbsimInitialize, BadInputNamesTheFileLineAndElement) {
  try {
    load("bad1", "<vt> 100 </vt>\n<windspeed> 3 </windspeed>\n");
    FAIL() << "an unknown element was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad1.xml:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("windspeed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hwind"), std::string::npos) << e.what();  // lists what is supported
  }
  EXPECT_THROW(load("bad2", "<vt> 10 </vt> <roc unit=\"FT/SEC\"> 50 </roc>\n"), ModelError);  // climb faster than vt
  EXPECT_THROW(load("bad3", "<running> 0.5 </running>\n"), ModelError);
  EXPECT_THROW(load("bad4", "<trim> sideways </trim>\n"), ModelError);
  EXPECT_THROW(load("bad5", "<vt unit=\"FURLONG\"> 1 </vt>\n"), ModelError);
}

// JSBSim's own first output row of the rudder-kick script: it started from rudder_kick_init
// (vc 200 kt at 1000 ft above the ground at sea level, gamma 0, beta 0) at vtrue 202.8745 kt.
TEST(JsbsimInitialize, CalibratedAirspeedGivesJsbsimsTrueAirspeed) {
  const std::string ref = std::string(FDMKIT_REFERENCE_DIR) + "/jsbsim";
  if (!fs::exists(ref)) GTEST_SKIP() << "no " << ref;
  const auto i = load_jsbsim_initialize(ref + "/root/aircraft/737/rudder_kick_init.xml", wgs84(), 0.0);
  const testing::CsvTable t = testing::read_csv(ref + "/out/rudder_kick.csv");
  const double vt_kts = t.values("/fdm/jsbsim/velocities/vtrue-kts").at(0);
  // Both use the US 1976 atmosphere and the same compressible-flow relation; the band is the
  // conversion constants' rounding (JSBSim's kt and ft factors carry 8 digits).
  EXPECT_NEAR(i.initial.v_EB_N.norm() / kKt, vt_kts, 2e-3);
  EXPECT_NEAR(i.initial.v_EB_N.z(), 0.0, 1e-9);
  ASSERT_EQ(i.running.size(), 1u);
  EXPECT_EQ(i.running[0], -1);
}

}  // namespace
}  // namespace fdmkit

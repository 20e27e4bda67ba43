// Geodetic/ECEF conversions and J2 gravitation against closed forms and the NESC sheet.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fdmkit/env/earth.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit {
namespace {

using units::deg;

TEST(Geodesy, KnownPoints) {
  const Vec3 eq = geodetic_to_ecef({0, 0, 0});
  EXPECT_NEAR(eq.x(), 6378137.0, 1e-9);
  const Vec3 np = geodetic_to_ecef({deg(90), 0, 0});
  EXPECT_NEAR(np.z(), 6378137.0 * (1 - 1 / 298.257223563), 1e-6);
  EXPECT_NEAR(np.x(), 0.0, 1e-9);
}

TEST(Geodesy, RoundTripTo1e9Metres) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-180.0, 180.0), alt(-5000.0, 1e6);
  for (int i = 0; i < 20000; ++i) {
    const Geodetic g{deg(lat(rng)), deg(lon(rng)), alt(rng)};
    const Vec3 r = geodetic_to_ecef(g);
    const Geodetic back = ecef_to_geodetic(r);
    const Vec3 r2 = geodetic_to_ecef(back);
    ASSERT_LT((r2 - r).norm(), 1e-9) << "lat " << g.lat << " alt " << g.alt;
    ASSERT_NEAR(back.alt, g.alt, 1e-8);
  }
  for (double la : {-90.0, 90.0, 0.0, 89.9999999}) {  // the poles and the equator exactly
    const Geodetic g{deg(la), deg(10.0), 1000.0};
    const Vec3 r = geodetic_to_ecef(g);
    EXPECT_LT((geodetic_to_ecef(ecef_to_geodetic(r)) - r).norm(), 1e-9) << la;
  }
}

TEST(Geodesy, ClosedFormAgreesWithTheExactRoundTripAndItsFrameWithREN) {
  // Points made from known geodetic coordinates (geodetic_to_ecef, in long double): the closed
  // form must give them back, and its NED frame must be R_EN of them, over every latitude
  // including the poles, from 1 km below the ellipsoid to 1000 km above it.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-180.0, 180.0), alt(-1000.0, 1e6);
  double worst_lat = 0.0, worst_alt = 0.0, worst_R = 0.0;
  for (int i = 0; i < 20000; ++i) {
    Geodetic g{deg(lat(rng)), deg(lon(rng)), alt(rng)};
    if (i == 0) g.lat = deg(90.0);
    if (i == 1) g.lat = deg(-90.0);
    if (i == 2) g.lat = 0.0;
    Geodetic got{};
    Mat3 R;
    ecef_to_geodetic_frame(geodetic_to_ecef(g), kWgs84, got, R);
    worst_lat = std::max(worst_lat, std::abs(got.lat - g.lat));
    worst_alt = std::max(worst_alt, std::abs(got.alt - g.alt));
    // At the poles the longitude is arbitrary; compare the frame where it is defined.
    if (std::abs(std::cos(g.lat)) > 1e-6) worst_R = std::max(worst_R, (R - R_EN(g.lat, g.lon)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_lat, 1e-15);
  EXPECT_LT(worst_alt, 1e-8);
  EXPECT_LT(worst_R, 1e-14);
}

TEST(Geodesy, LocateIsGeodeticAndRInTogether) {
  EarthModel earth;  // WGS84, rotating
  const Vec3 r_I = earth.position_I({deg(37.6), deg(-122.4), 3048.0}, 1234.5);
  Geodetic g{};
  Mat3 R_IN;
  earth.locate(r_I, 1234.5, g, R_IN);
  const Geodetic ref = ecef_to_geodetic(earth.R_IE(1234.5).transpose() * r_I);
  EXPECT_NEAR(g.lat, deg(37.6), 1e-15);
  EXPECT_NEAR(g.lon, deg(-122.4), 1e-15);
  EXPECT_NEAR(g.alt, 3048.0, 1e-8);
  EXPECT_LT((R_IN - earth.R_IE(1234.5) * R_EN(ref.lat, ref.lon)).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Geodesy, GeocentricLatitudeOfNescCase11) {
  // Initial_Conditions sheet: geodetic 36.019166666 deg at 10013 ft -> geocentric 35.836398440 deg.
  const Ellipsoid e{20925646.99508 * units::kFtToM, 1 / 298.257223563};
  const Vec3 r = geodetic_to_ecef({deg(36.019166666666663), deg(-75.674444444444447), 10013 * units::kFtToM}, e);
  EXPECT_NEAR(units::to_deg(ecef_to_geocentric(r).lat), 35.836398440069324, 1e-10);
}

TEST(Gravity, J2MatchesNescSheet) {
  // Gravitation components (inertial, ft/s^2) of the NESC sheet, cases 1 and 11.
  const double ft = units::kFtToM;
  const Ellipsoid e{20925646.99508 * ft, 1 / 298.257223563};
  const double gm = 1.407644311e16 * ft * ft * ft, j2 = 1.08262982e-3;
  const Vec3 r1 = geodetic_to_ecef({0, 0, 30000 * ft}, e);
  const Vec3 g1 = j2_gravitation(r1, gm, e.a, j2) / ft;
  EXPECT_NEAR(g1.x(), -32.106536985533239, 1e-9);
  // The sheet places the vehicle at "radius to vehicle" along the geocentric latitude.
  const Vec3 r11 = geocentric_to_ecef({deg(35.836398440069324), deg(-75.674444444444447), 20911531.060331363 * ft});
  const Vec3 g11 = j2_gravitation(r11, gm, e.a, j2) / ft;
  EXPECT_NEAR(g11.x(), -6.4495167652727901, 1e-8);
  EXPECT_NEAR(g11.y(), 25.255392727004725, 1e-8);
  EXPECT_NEAR(g11.z(), -18.885797251827025, 1e-8);
}

TEST(Gravity, InverseSquareAndFlat) {
  EarthModel e;
  e.shape = EarthShape::Spherical;
  e.gravity = GravityModel::InverseSquare;
  e.ellipsoid = {6371000.0, 0.0};
  const Vec3 r(7000000.0, 0, 0);
  EXPECT_NEAR(e.gravitation_I(r, 0.0, e.geodetic(r, 0.0)).x(), -e.gm / (7e6 * 7e6), 1e-12);
  EarthModel flat;
  flat.shape = EarthShape::Flat;
  flat.rotating = false;
  flat.gravity = GravityModel::Constant;
  EXPECT_DOUBLE_EQ(flat.gravitation_I(Vec3::Zero(), 0.0, {0, 0, 0}).z(), 9.80665);
}

}  // namespace
}  // namespace fdmkit

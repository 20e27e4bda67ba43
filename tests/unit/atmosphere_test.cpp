// US 1976 atmosphere against the standard's printed table values and against a hydrostatic
// integration done here from the defining constants (geometric altitude, inverse-square gravity).
#include <gtest/gtest.h>

#include <cmath>

#include "fdmkit/env/atmosphere.hpp"

namespace fdmkit {
namespace {

struct Row {
  double z_m, T_k, p_pa, rho;
};
// NOAA-S/T 76-1562 (1976), Table I, geometric altitudes.
const Row kTable[] = {
    {0.0, 288.150, 101325.0, 1.2250},
    {1000.0, 281.651, 89874.6, 1.1117},
    {5000.0, 255.676, 54048.3, 0.73643},
    {11000.0, 216.774, 22699.9, 0.36480},
    {20000.0, 216.650, 5529.3, 0.088910},
    {32000.0, 228.490, 889.06, 0.013555},
    {86000.0, 186.87, 0.37338, 6.958e-6},
    {-2000.0, 301.154, 127774.0, 1.4782},
};

TEST(Atmosphere, MatchesPublishedTable) {
  const Atmosphere atm;
  for (const Row& r : kTable) {
    const auto s = atm.at_geometric(r.z_m);
    EXPECT_NEAR(s.temperature, r.T_k, 0.01) << r.z_m;
    EXPECT_NEAR(s.pressure / r.p_pa, 1.0, 2e-4) << r.z_m;
    EXPECT_NEAR(s.density / r.rho, 1.0, 5e-4) << r.z_m;
  }
}

// The density altitude of each printed density is the row's altitude. The table's densities have
// five figures (a relative rounding of up to 5e-5 of the last digit's place), and a relative
// density error e moves the height by about e times the density scale height (< 10 km here).
TEST(Atmosphere, DensityAltitudeOfThePrintedDensities) {
  for (const Row& r : kTable) {
    if (r.z_m >= 86000.0) continue;  // the top: 4 figures, and the function's ceiling
    const double scale_height_m = 10000.0;
    const double rounding = 0.5 * std::pow(10.0, std::floor(std::log10(r.rho)) - 4.0) / r.rho;
    EXPECT_NEAR(density_altitude_m(r.rho), r.z_m, rounding * scale_height_m + 1e-6) << r.z_m;
  }
  EXPECT_EQ(density_altitude_m(0.0), us1976::kMaxGeometricAltitude);
  EXPECT_EQ(density_altitude_m(std::nan("")), us1976::kMaxGeometricAltitude);
}

TEST(Atmosphere, SeaLevelDerivedValues) {
  const auto s = Atmosphere().at_geometric(0.0);
  EXPECT_NEAR(s.sound_speed, 340.294, 1e-3);      // Table I
  EXPECT_NEAR(s.viscosity, 1.7894e-5, 1e-9);      // Table I
}

// dp/dz = -rho g(z), rho = p M0 / (R* T_M), integrated in geometric altitude with RK4 from sea
// level: independent of the geopotential bookkeeping of the implementation.
TEST(Atmosphere, HydrostaticIntegrationFromDefiningConstants) {
  using namespace us1976;
  // Molecular-scale temperature from the geopotential profile (Table 4), written out here.
  auto T_M = [](double z) {
    const double H = kEarthRadius * z / (kEarthRadius + z);
    const double Hb[] = {0, 11000, 20000, 32000, 47000, 51000, 71000, 84852};
    const double L[] = {-6.5e-3, 0, 1e-3, 2.8e-3, 0, -2.8e-3, -2e-3};
    double T = 288.15;
    for (int i = 0; i < 7; ++i) {
      const double top = Hb[i + 1];
      if (H <= top || i == 6) return T + L[i] * (H - Hb[i]);
      T += L[i] * (top - Hb[i]);
    }
    return T;
  };
  auto dpdz = [&](double z, double p) {
    const double g = kG0 * std::pow(kEarthRadius / (kEarthRadius + z), 2);
    return -p * kMolarMass / (kGasConstant * T_M(z)) * g;
  };
  const Atmosphere atm;
  double p = kSeaLevelPressure, z = 0.0;
  const double h = 5.0;
  for (double target : {5000.0, 11000.0, 25000.0, 50000.0, 79000.0}) {
    while (z < target - 1e-9) {
      const double k1 = dpdz(z, p), k2 = dpdz(z + h / 2, p + h / 2 * k1);
      const double k3 = dpdz(z + h / 2, p + h / 2 * k2), k4 = dpdz(z + h, p + h * k3);
      p += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      z += h;
    }
    EXPECT_NEAR(atm.at_geometric(z).pressure / p, 1.0, 1e-6) << "z = " << z;
    EXPECT_NEAR(atm.at_geometric(z).density, p * kMolarMass / (kGasConstant * T_M(z)), 1e-6 * p) << z;
  }
}

TEST(Atmosphere, GeopotentialRoundTrip) {
  for (double z : {-5000.0, 0.0, 1234.5, 11019.1, 86000.0}) {
    EXPECT_NEAR(geopotential_to_geometric(geometric_to_geopotential(z)), z, 1e-8);
  }
  // 11 km geopotential is 11019.1 m geometric (Table I note).
  EXPECT_NEAR(geopotential_to_geometric(11000.0), 11019.07, 0.01);
}

TEST(Atmosphere, NonStandardDay) {
  const Atmosphere hot(15.0, 102000.0);
  const auto s = hot.at_geometric(0.0);
  EXPECT_NEAR(s.temperature, 303.15, 1e-9);
  EXPECT_NEAR(s.pressure, 102000.0, 1e-9);
  EXPECT_NEAR(s.density, 102000.0 / (287.05287 * 303.15), 1e-4);  // ideal gas, R = R*/M0
}

TEST(Atmosphere, ClampsOutsideRangeWithoutNaN) {
  const Atmosphere atm;
  const auto hi = atm.at_geometric(200000.0);
  const auto lo = atm.at_geometric(-20000.0);
  EXPECT_TRUE(std::isfinite(hi.density) && std::isfinite(lo.density));
  EXPECT_FALSE(Atmosphere::in_range(200000.0));
  EXPECT_DOUBLE_EQ(hi.pressure, atm.at_geometric(86000.0).pressure);
}

}  // namespace
}  // namespace fdmkit

#pragma once
// Shared by the trim, linearisation, modes and stability tests: the environments of the
// published conditions, and an independent implementation of the Aerosonde's aerodynamics and
// propeller written from ../shared/reference/aircraft/aerosonde.md (the oracle; it does not call
// fdmkit's aerodynamics).
#include <cmath>
#include <numbers>
#include <string>

#include "fdmkit/env/environment.hpp"

namespace fdmkit::testing {

inline const std::string kSourceDir = FDMKIT_SOURCE_DIR;

// Flat, non-rotating Earth with constant gravity g and sea-level density rho0 (the pressure
// scaled, as scenarios/aerosonde_trim.toml does).
inline Environment flat_environment(double g, double rho0 = 0.0) {
  Environment env;
  env.earth.shape = EarthShape::Flat;
  env.earth.rotating = false;
  env.earth.gravity = GravityModel::Constant;
  env.earth.constant_gravity = g;
  if (rho0 > 0.0) {
    const double rho_std = Atmosphere().at_geometric(0.0).density;
    env.atmosphere = Atmosphere(0.0, 101325.0 * rho0 / rho_std);
  }
  return env;
}

// Beard & McLain's Aerosonde (aerosonde.md), rates zero.
namespace aerosonde {
inline constexpr double kMass = 11.0, kS = 0.55, kG = 9.81, kRho = 1.2682;
inline constexpr double kCL0 = 0.23, kCLa = 5.61, kCLde = 0.13, kCDp = 0.0, kCDde = 0.0135;
inline constexpr double kCm0 = 0.0135, kCma = -2.74, kCmde = -0.99, kM = 50.0, kAlpha0 = 0.47;
inline constexpr double kChord = 0.18994, kSpan = 2.8956, kOswald = 0.9;
// Induced-drag factor of the parabolic polar: 1 / (pi e AR), AR = b^2 / S.
inline constexpr double kInduced = 1.0 / (std::numbers::pi * kOswald * kSpan * kSpan / kS);
// Motor constants: 145 rpm per volt as V s/rad, KQ = KV.
inline constexpr double kKV = 60.0 / (2.0 * std::numbers::pi * 145.0);

inline double sigma(double a) {
  const double e1 = std::exp(-kM * (a - kAlpha0)), e2 = std::exp(kM * (a + kAlpha0));
  return (1.0 + e1 + e2) / ((1.0 + e1) * (1.0 + e2));
}
inline double cl(double a, double de) {
  const double s = sigma(a);
  const double plate = 2.0 * (a >= 0 ? 1.0 : -1.0) * std::sin(a) * std::sin(a) * std::cos(a);
  return (1.0 - s) * (kCL0 + kCLa * a) + s * plate + kCLde * de;
}
// The authors' parabolic polar (book ch. 4, mavsim): C_Dp + (C_L0 + C_Lalpha alpha)^2 / (pi e AR),
// the attached linear lift squared (no elevator lift, no stall blend), plus C_Ddelta_e delta_e.
inline double cd(double a, double de) {
  const double cl_lin = kCL0 + kCLa * a;
  return kCDp + kInduced * cl_lin * cl_lin + kCDde * de;
}

// Thrust of the motor and propeller (aerosonde.md, "Propulsion").
// KV defaults to 60 / (2 pi 145), the value aerosonde.md derives.
inline double thrust(double rho, double va, double throttle, double KV = kKV) {
  constexpr double pi = std::numbers::pi;
  const double D = 0.508, KQ = KV, R = 0.042, i0 = 1.5;
  const double CT0 = 0.09357, CT1 = -0.06044, CT2 = -0.1079;
  const double CQ0 = 0.005230, CQ1 = 0.004970, CQ2 = -0.01664;
  const double vin = 44.4 * throttle;
  const double a = rho * std::pow(D, 5) * CQ0 / (4.0 * pi * pi);
  const double b = rho * std::pow(D, 4) * CQ1 * va / (2.0 * pi) + KQ * KV / R;
  const double c = rho * std::pow(D, 3) * CQ2 * va * va - KQ * vin / R + KQ * i0;
  const double omega = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  const double J = 2.0 * pi * va / (omega * D);
  return rho * std::pow(D, 4) * (CT2 * J * J + CT1 * J + CT0) * omega * omega / (4.0 * pi * pi);
}
}  // namespace aerosonde

}  // namespace fdmkit::testing

#pragma once
// US Standard Atmosphere 1976, 0 to 86 km geometric (and down to -5 km, the standard's tables),
// with sea-level temperature and pressure offsets for non-standard days.

namespace fdmkit {

struct AtmosphereSample {
  double temperature;  // K (kinetic)
  double pressure;     // Pa
  double density;      // kg/m^3
  double sound_speed;  // m/s
  double viscosity;    // dynamic viscosity, Pa s
};

// Defining constants of the 1976 standard (NOAA-S/T 76-1562, tables 2-5).
namespace us1976 {
inline constexpr double kEarthRadius = 6356766.0;     // r0, m (for geopotential altitude)
inline constexpr double kG0 = 9.80665;                // m/s^2
inline constexpr double kGasConstant = 8.31432e3;     // R*, J/(kmol K)
inline constexpr double kMolarMass = 28.9644;         // M0, kg/kmol
inline constexpr double kGamma = 1.40;
inline constexpr double kSutherlandBeta = 1.458e-6;   // kg/(m s K^0.5)
inline constexpr double kSutherlandS = 110.4;         // K
inline constexpr double kSeaLevelTemperature = 288.15;
inline constexpr double kSeaLevelPressure = 101325.0;
inline constexpr double kMaxGeometricAltitude = 86000.0;
inline constexpr double kMinGeometricAltitude = -5000.0;
}  // namespace us1976

double geometric_to_geopotential(double z_m);
double geopotential_to_geometric(double h_m);

// Density altitude: the geometric altitude at which the standard day's density is `density_kgpm3`
// (the barometric formula solved for the height in the layer that holds the density; JSBSim's
// atmosphere/density-altitude). Above the standard's 86 km top, or for no density, 86 km.
double density_altitude_m(double density_kgpm3);

class Atmosphere {
 public:
  // A non-standard day: the temperature profile is shifted by `sea_level_temperature_offset_k`
  // at every height (the common "ISA + dT" convention) and the pressure profile is scaled by
  // sea_level_pressure_pa / 101325.
  explicit Atmosphere(double sea_level_temperature_offset_k = 0.0,
                      double sea_level_pressure_pa = us1976::kSeaLevelPressure);

  // Geometric altitude (m). Outside [-5 km, 86 km] the value is clamped to the nearest limit,
  // which keeps the step free of NaN; callers that care check in_range().
  AtmosphereSample at_geometric(double alt_m) const;
  AtmosphereSample at_geopotential(double h_m) const;
  static bool in_range(double alt_geometric_m) {
    return alt_geometric_m >= us1976::kMinGeometricAltitude &&
           alt_geometric_m <= us1976::kMaxGeometricAltitude;
  }

  double temperature_offset_k() const { return dT_; }
  double sea_level_pressure_pa() const { return p0_; }

 private:
  double dT_;
  double p0_;
};

}  // namespace fdmkit

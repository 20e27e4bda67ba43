// The names `fdmkit compare` knows without a map: JSBSim's property names (as its CSV output
// writes them, units in the name) and the NESC check cases' column names, each with the fdmkit
// channel it is and the conversion to that channel's unit; and the unit names of the map file.
#include <cmath>

#include "fdmkit/io/compare.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit {
namespace {

using namespace units;
constexpr double kFtLbfToNm = kLbfToN * kFtToM;

// A row of the tables below: the file's name, the fdmkit channel, the factor to its unit.
struct Row {
  std::string name, channel;
  double scale;
};

std::vector<BuiltinName> with_source(const std::vector<Row>& rows, const std::string& source) {
  std::vector<BuiltinName> v;
  for (const Row& r : rows) v.push_back({r.name, r.channel, r.scale, 0.0, source});
  return v;
}

// Each JSBSim quantity in the units its property names carry. Frames and reference points as
// fdmkit's channels (docs/compare.md): velocities u/v/w and v-north.. relative to the Earth, pi/qi/ri
// relative to inertial space (fdmkit's p_degps ...; JSBSim's p-rad_sec is relative to the Earth
// and has no fdmkit channel), aerodynamic moments about the CG, body axes. weight-lbs is the
// mass in pounds-mass (JSBSim divides it by g0 in ft/s^2 to get slugs).
std::vector<BuiltinName> jsbsim_names() {
  std::vector<Row> v = {
      {"simulation/sim-time-sec", "time_s", 1.0},
      {"position/lat-geod-deg", "lat_deg", 1.0},
      {"position/lat-geod-rad", "lat_deg", kRadToDeg},
      {"position/long-gc-deg", "lon_deg", 1.0},
      {"position/long-gc-rad", "lon_deg", kRadToDeg},
      {"position/h-sl-meters", "alt_msl_m", 1.0},
      {"position/h-sl-ft", "alt_msl_m", kFtToM},
      {"velocities/v-north-fps", "v_north_mps", kFtToM},
      {"velocities/v-east-fps", "v_east_mps", kFtToM},
      {"velocities/v-down-fps", "v_down_mps", kFtToM},
      {"velocities/h-dot-fps", "climb_rate_mps", kFtToM},
      {"velocities/u-fps", "u_mps", kFtToM},
      {"velocities/v-fps", "v_mps", kFtToM},
      {"velocities/w-fps", "w_mps", kFtToM},
      {"attitude/phi-deg", "phi_deg", 1.0},
      {"attitude/theta-deg", "theta_deg", 1.0},
      {"attitude/psi-deg", "psi_deg", 1.0},
      {"attitude/phi-rad", "phi_deg", kRadToDeg},
      {"attitude/theta-rad", "theta_deg", kRadToDeg},
      {"attitude/psi-rad", "psi_deg", kRadToDeg},
      {"attitude/roll-rad", "phi_deg", kRadToDeg},
      {"attitude/pitch-rad", "theta_deg", kRadToDeg},
      {"attitude/heading-true-rad", "psi_deg", kRadToDeg},
      {"velocities/pi-rad_sec", "p_degps", kRadToDeg},
      {"velocities/qi-rad_sec", "q_degps", kRadToDeg},
      {"velocities/ri-rad_sec", "r_degps", kRadToDeg},
      {"velocities/vtrue-kts", "tas_mps", kKtToMps},
      {"velocities/vt-fps", "tas_mps", kFtToM},
      {"velocities/mach", "mach", 1.0},
      {"aero/alpha-deg", "alpha_deg", 1.0},
      {"aero/alpha-rad", "alpha_deg", kRadToDeg},
      {"aero/beta-deg", "beta_deg", 1.0},
      {"aero/beta-rad", "beta_deg", kRadToDeg},
      {"aero/qbar-psf", "qbar_pa", kPsfToPa},
      {"atmosphere/rho-slugs_ft3", "density_kgpm3", kSlugPerFt3ToKgPerM3},
      {"atmosphere/T-R", "temperature_k", kRankineToKelvin},
      {"atmosphere/P-psf", "pressure_pa", kPsfToPa},
      {"atmosphere/a-fps", "sound_speed_mps", kFtToM},
      {"forces/fbx-aero-lbs", "fx_aero_n", kLbfToN},
      {"forces/fby-aero-lbs", "fy_aero_n", kLbfToN},
      {"forces/fbz-aero-lbs", "fz_aero_n", kLbfToN},
      {"moments/l-aero-lbsft", "mx_aero_nm", kFtLbfToNm},
      {"moments/m-aero-lbsft", "my_aero_nm", kFtLbfToNm},
      {"moments/n-aero-lbsft", "mz_aero_nm", kFtLbfToNm},
      {"forces/fbx-prop-lbs", "fx_thrust_n", kLbfToN},
      {"forces/fby-prop-lbs", "fy_thrust_n", kLbfToN},
      {"forces/fbz-prop-lbs", "fz_thrust_n", kLbfToN},
      {"forces/fbx-gear-lbs", "fx_gear_n", kLbfToN},
      {"forces/fby-gear-lbs", "fy_gear_n", kLbfToN},
      {"forces/fbz-gear-lbs", "fz_gear_n", kLbfToN},
      {"inertia/weight-lbs", "mass_kg", kLbmToKg},
      {"inertia/mass-slugs", "mass_kg", kSlugToKg},
      // Sign conventions as fdmkit's: elevator trailing edge down, rudder trailing edge left
      // (docs/aircraft-format.md). JSBSim's left-aileron-pos-rad is one surface, not fdmkit's
      // aileron_pos_rad: pair it in a map if its convention is known.
      {"fcs/elevator-pos-rad", "elevator_pos_rad", 1.0},
      {"fcs/elevator-pos-deg", "elevator_pos_rad", kDegToRad},
      {"fcs/rudder-pos-rad", "rudder_pos_rad", 1.0},
      {"fcs/rudder-pos-deg", "rudder_pos_rad", kDegToRad},
      {"fcs/throttle-pos-norm", "throttle_pos_frac", 1.0},
      {"fcs/flap-pos-deg", "flap_pos_rad", kDegToRad},
      {"fcs/flap-pos-rad", "flap_pos_rad", 1.0},
      {"gear/gear-pos-norm", "gear_pos_frac", 1.0},
  };
  for (int i = 0; i < 4; ++i) {
    const std::string e = "propulsion/engine[" + std::to_string(i) + "]/";
    const std::string c = "engine_" + std::to_string(i) + "_";
    v.push_back({e + "thrust-lbs", c + "thrust_n", kLbfToN});
    v.push_back({e + "engine-rpm", c + "rpm", 1.0});
    if (i == 0) {  // JSBSim names engine 0 without its index too
      v.push_back({"propulsion/engine/thrust-lbs", c + "thrust_n", kLbfToN});
      v.push_back({"propulsion/engine/engine-rpm", c + "rpm", 1.0});
    }
  }
  return with_source(v, "jsbsim");
}

// The NESC check cases' columns (NASA/TM-2015-218675; ../shared/reference/INDEX.md).
// bodyAngularRateWrtEi is relative to inertial space, as fdmkit's p_degps; gePosition is ECEF;
// aero moments about the CG.
std::vector<BuiltinName> nesc_names() {
  const std::vector<Row> v = {
      {"time", "time_s", 1.0},
      {"altitudeMsl_ft", "alt_msl_m", kFtToM},
      {"latitude_deg", "lat_deg", 1.0},
      {"longitude_deg", "lon_deg", 1.0},
      {"gePosition_ft_X", "ecef_x_m", kFtToM},
      {"gePosition_ft_Y", "ecef_y_m", kFtToM},
      {"gePosition_ft_Z", "ecef_z_m", kFtToM},
      {"feVelocity_ft_s_X", "v_north_mps", kFtToM},
      {"feVelocity_ft_s_Y", "v_east_mps", kFtToM},
      {"feVelocity_ft_s_Z", "v_down_mps", kFtToM},
      {"altitudeRateWrtMsl_ft_min", "climb_rate_mps", kFtToM / 60.0},
      {"eulerAngle_deg_Roll", "phi_deg", 1.0},
      {"eulerAngle_deg_Pitch", "theta_deg", 1.0},
      {"eulerAngle_deg_Yaw", "psi_deg", 1.0},
      {"bodyAngularRateWrtEi_deg_s_Roll", "p_degps", 1.0},
      {"bodyAngularRateWrtEi_deg_s_Pitch", "q_degps", 1.0},
      {"bodyAngularRateWrtEi_deg_s_Yaw", "r_degps", 1.0},
      {"localGravity_ft_s2", "gravity_mps2", kFtToM},
      {"speedOfSound_ft_s", "sound_speed_mps", kFtToM},
      {"airDensity_slug_ft3", "density_kgpm3", kSlugPerFt3ToKgPerM3},
      {"ambientPressure_lbf_ft2", "pressure_pa", kPsfToPa},
      {"ambientTemperature_dgR", "temperature_k", kRankineToKelvin},
      {"aero_bodyForce_lbf_X", "fx_aero_n", kLbfToN},
      {"aero_bodyForce_lbf_Y", "fy_aero_n", kLbfToN},
      {"aero_bodyForce_lbf_Z", "fz_aero_n", kLbfToN},
      {"aero_bodyMoment_ftlbf_L", "mx_aero_nm", kFtLbfToNm},
      {"aero_bodyMoment_ftlbf_M", "my_aero_nm", kFtLbfToNm},
      {"aero_bodyMoment_ftlbf_N", "mz_aero_nm", kFtLbfToNm},
      {"mach", "mach", 1.0},
      {"dynamicPressure_lbf_ft2", "qbar_pa", kPsfToPa},
      {"trueAirspeed_nmi_h", "tas_mps", kKtToMps},
  };
  return with_source(v, "nesc");
}

}  // namespace

const std::vector<BuiltinName>& builtin_names() {
  static const std::vector<BuiltinName> names = [] {
    auto v = jsbsim_names();
    const auto n = nesc_names();
    v.insert(v.end(), n.begin(), n.end());
    return v;
  }();
  return names;
}

const std::vector<UnitDef>& compare_units() {
  static const std::vector<UnitDef> u = {
      {"m", "length", 1.0}, {"meters", "length", 1.0}, {"km", "length", 1000.0}, {"ft", "length", kFtToM},
      {"in", "length", 0.0254}, {"nmi", "length", kNmiToM},
      {"mps", "speed", 1.0}, {"fps", "speed", kFtToM}, {"ft_s", "speed", kFtToM}, {"kts", "speed", kKtToMps},
      {"kt", "speed", kKtToMps}, {"nmi_h", "speed", kKtToMps}, {"kmh", "speed", 1.0 / 3.6},
      {"ft_min", "speed", kFtToM / 60.0}, {"fpm", "speed", kFtToM / 60.0},
      {"mps2", "acceleration", 1.0}, {"ft_s2", "acceleration", kFtToM}, {"fps2", "acceleration", kFtToM},
      {"rad", "angle", 1.0}, {"deg", "angle", kDegToRad},
      {"radps", "angular_rate", 1.0}, {"rad_sec", "angular_rate", 1.0}, {"rad_s", "angular_rate", 1.0},
      {"degps", "angular_rate", kDegToRad}, {"deg_sec", "angular_rate", kDegToRad}, {"deg_s", "angular_rate", kDegToRad},
      {"n", "force", 1.0}, {"lbf", "force", kLbfToN}, {"lbs", "force", kLbfToN},
      {"nm", "moment", 1.0}, {"lbsft", "moment", kFtLbfToNm}, {"ftlbf", "moment", kFtLbfToNm},
      {"pa", "pressure", 1.0}, {"psf", "pressure", kPsfToPa}, {"lbf_ft2", "pressure", kPsfToPa},
      {"psi", "pressure", kLbfToN / (0.0254 * 0.0254)}, {"hpa", "pressure", 100.0},
      {"k", "temperature", 1.0}, {"dgr", "temperature", kRankineToKelvin}, {"R", "temperature", kRankineToKelvin},
      {"degc", "temperature", 1.0, 273.15}, {"degf", "temperature", kRankineToKelvin, 459.67 * kRankineToKelvin},
      {"kg", "mass", 1.0}, {"lbm", "mass", kLbmToKg}, {"slug", "mass", kSlugToKg}, {"slugs", "mass", kSlugToKg},
      {"kgpm3", "density", 1.0}, {"slugs_ft3", "density", kSlugPerFt3ToKgPerM3},
      {"slug_ft3", "density", kSlugPerFt3ToKgPerM3},
      {"frac", "fraction", 1.0}, {"norm", "fraction", 1.0}, {"pct", "fraction", 0.01},
      {"s", "time", 1.0}, {"sec", "time", 1.0}, {"min", "time", 60.0},
  };
  return u;
}

const UnitDef* unit_of_name(const std::string& column) {
  const UnitDef* best = nullptr;
  for (const UnitDef& u : compare_units()) {
    const std::string& n = u.name;
    if (column.size() <= n.size() || column.compare(column.size() - n.size(), n.size(), n) != 0) continue;
    const char sep = column[column.size() - n.size() - 1];
    if (sep != '_' && sep != '-') continue;
    if (!best || n.size() > best->name.size()) best = &u;  // ft_s over s, rad_sec over sec
  }
  return best;
}

double angle_period_of(const std::string& channel) {
  const UnitDef* u = unit_of_name(channel);
  if (!u || u->dimension != "angle") return 0.0;
  return u->name == "deg" ? 360.0 : 2.0 * kPi;
}

}  // namespace fdmkit

// Dimensional stability derivatives -> non-dimensional coefficients, inverting the relations of
// Nelson, "Flight Stability and Automatic Control" (2nd ed., tables 3.5, 4.4, 5.1 and 5.2) for
// stability axes at a reference condition u0, rho (theta0 = 0, the model's body axes being the
// stability axes of that condition). With Q = rho u0^2 / 2 and k = Q S / (m u0):
//   X_u = -2 C_D0 k (C_Du = 0, thrust independent of speed)   -> C_D0  = -X_u / (2k)
//   Z_u = -2 C_L0 k (C_Lu = 0)                                -> C_L0  = -Z_u / (2k)
//   X_w = -(C_Dalpha - C_L0) k                                -> C_Da  = C_L0 - X_w / k
//   Z_w = -(C_Lalpha + C_D0) k                                -> C_La  = -Z_w / k - C_D0
//   Z_wdot = -C_Lalphadot (c / 2u0) k,  Z_q = -C_Lq (c / 2u0) Q S / m
//   M_w = C_malpha Q S c / (u0 Iy),  M_wdot = C_malphadot (c / 2u0) Q S c / (u0 Iy),
//   M_q = C_mq (c / 2u0) Q S c / Iy
//   Y_v = C_Ybeta Q S / (m u0) (or Y_beta = C_Ybeta Q S / m), Y_p,r = C_Yp,r (b / 2u0) Q S / m;
//     the native CY is the body side force on top of the drag, which acts along the relative
//     wind and so adds -C_D0 beta: the native CY_beta is C_Ybeta + C_D0
//   L_beta = C_lbeta Q S b / Ix,  L_p,r = C_lp,r (b / 2u0) Q S b / Ix  (N likewise with Iz)
//   control derivatives (per rad): X, Z, Y = -C_D, -C_L, C_Y Q S / m; M = C_m Q S c / Iy; L, N = C Q S b / I
// M_u (a speed derivative of the pitching moment) has no native counterpart and is refused.
#include "aircraft_dimensional.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "fdmkit/math/units.hpp"

namespace fdmkit {
namespace {

struct Unit {
  const char* suffix;
  double to_si;
};
struct Key {
  const char* base;
  std::vector<Unit> units;
};

constexpr double kFt = units::kFtToM;

const std::vector<Key>& keys() {
  static const std::vector<Unit> per_s{{"per_s", 1.0}}, per_s2{{"per_s2", 1.0}};
  static const std::vector<Unit> accel{{"mps2", 1.0}, {"ftps2", kFt}}, speed{{"mps", 1.0}, {"ftps", kFt}};
  static const std::vector<Unit> per_ls{{"per_m_s", 1.0}, {"per_ft_s", 1.0 / kFt}}, per_l{{"per_m", 1.0}, {"per_ft", 1.0 / kFt}};
  static const std::vector<Key> k{
      {"X_u", per_s},  {"X_w", per_s},  {"Z_u", per_s},  {"Z_w", per_s},  {"Z_q", speed},
      {"M_u", per_ls}, {"M_w", per_ls}, {"M_wdot", per_l}, {"M_q", per_s},
      {"X_elevator", accel}, {"Z_elevator", accel}, {"M_elevator", per_s2},
      {"Y_v", per_s}, {"Y_beta", accel}, {"Y_p", speed}, {"Y_r", speed},
      {"L_beta", per_s2}, {"L_p", per_s}, {"L_r", per_s}, {"N_beta", per_s2}, {"N_p", per_s}, {"N_r", per_s},
      {"Y_aileron", accel}, {"Y_rudder", accel}, {"L_aileron", per_s2}, {"L_rudder", per_s2},
      {"N_aileron", per_s2}, {"N_rudder", per_s2}};
  return k;
}

}  // namespace

void parse_dimensional_derivatives(TomlSection& sec, const MassProperties& mp, const ReferenceGeometry& ref,
                                   AeroModel& aero) {
  const double u0 = sec.require_quantity("reference_tas", Dim::Speed);
  if (!(u0 > 0.0)) sec.fail("reference_tas_mps", "expected a reference airspeed > 0");
  double rho = 0.0;
  if (auto r = sec.number("reference_density_kgpm3")) rho = *r;
  else if (auto r2 = sec.number("reference_density_slugpft3")) rho = *r2 * units::kSlugPerFt3ToKgPerM3;
  else sec.fail_missing("reference_density_kgpm3", "missing: the air density of the reference condition (_kgpm3 or _slugpft3)");
  if (!(rho > 0.0)) sec.fail("reference_density_kgpm3", "expected a density > 0");
  if (!(ref.chord > 0.0) || !(ref.span > 0.0))
    sec.fail("reference_tas_mps", "dimensional derivatives need a chord and a span > 0 in [reference]");

  // Read every key: <base>_<unit>; missing derivatives are zero.
  std::vector<double> val(keys().size(), 0.0);
  double z_wdot = sec.number("Z_wdot").value_or(0.0);
  bool have_y_beta = false, have_y_v = false;
  for (const std::string& key : sec.keys()) {
    if (key == "Z_wdot" || key.rfind("reference_", 0) == 0) continue;
    bool matched = false;
    for (std::size_t i = 0; i < keys().size() && !matched; ++i) {
      const Key& k = keys()[i];
      for (const Unit& u : k.units) {
        if (key == std::string(k.base) + "_" + u.suffix) {
          val[i] = sec.require_number(key) * u.to_si;
          matched = true;
          if (std::string(k.base) == "Y_beta") have_y_beta = true;
          if (std::string(k.base) == "Y_v") have_y_v = true;
          break;
        }
      }
    }
    if (!matched) {
      std::string list;
      for (const Key& k : keys())
        for (const Unit& u : k.units) list += (list.empty() ? "" : " ") + std::string(k.base) + "_" + u.suffix;
      sec.fail(key, "unknown dimensional derivative; expected one of Z_wdot " + list +
                        " (and reference_tas_<speed unit>, reference_density_kgpm3 | _slugpft3)");
    }
  }
  if (have_y_beta && have_y_v) sec.fail("Y_beta_mps2", "give Y_v_per_s or Y_beta_*, not both");
  auto get = [&](const char* base) {
    for (std::size_t i = 0; i < keys().size(); ++i)
      if (std::string(keys()[i].base) == base) return val[i];
    return 0.0;
  };
  if (get("M_u") != 0.0)
    sec.fail("M_u_per_m_s", "a pitching-moment speed derivative has no native counterpart; it is not supported");

  const double m = mp.mass, S = ref.area, c = ref.chord, b = ref.span;
  const double Ix = mp.inertia_B(0, 0), Iy = mp.inertia_B(1, 1), Iz = mp.inertia_B(2, 2);
  const double Q = 0.5 * rho * u0 * u0;
  const double QS = Q * S;
  const double k = QS / (m * u0);
  const double c2u = c / (2.0 * u0), b2u = b / (2.0 * u0);

  const double CD0 = -get("X_u") / (2.0 * k);
  const double CL0 = -get("Z_u") / (2.0 * k);
  const double CDa = CL0 - get("X_w") / k;
  const double CLa = -get("Z_w") / k - CD0;
  const double CLad = -z_wdot / (c2u * k);
  const double CLq = -get("Z_q") * m / (c2u * QS);
  const double pitch = QS * c / Iy;
  const double Cma = get("M_w") * u0 / pitch;
  const double Cmad = get("M_wdot") * u0 / (pitch * c2u);
  const double Cmq = get("M_q") / (pitch * c2u);
  const double CLde = -get("Z_elevator") * m / QS;
  const double CDde = -get("X_elevator") * m / QS;
  const double Cmde = get("M_elevator") / pitch;
  const double CYb = (have_y_beta ? get("Y_beta") * m / QS : get("Y_v") * m * u0 / QS) + CD0;
  const double CYp = get("Y_p") * m / (b2u * QS), CYr = get("Y_r") * m / (b2u * QS);
  const double roll = QS * b / Ix, yaw = QS * b / Iz;
  const double Clb = get("L_beta") / roll, Clp = get("L_p") / (roll * b2u), Clr = get("L_r") / (roll * b2u);
  const double Cnb = get("N_beta") / yaw, Cnp = get("N_p") / (yaw * b2u), Cnr = get("N_r") / (yaw * b2u);
  const double CYda = get("Y_aileron") * m / QS, CYdr = get("Y_rudder") * m / QS;
  const double Clda = get("L_aileron") / roll, Cldr = get("L_rudder") / roll;
  const double Cnda = get("N_aileron") / yaw, Cndr = get("N_rudder") / yaw;

  auto add = [&](Coef coef, double scale, AeroVar var, bool static_lift = false) {
    if (scale == 0.0) return;
    AeroTerm t;
    t.coef = coef;
    t.scale = scale;
    t.multiply_by = var;
    t.static_lift = static_lift;
    aero.terms.push_back(t);
    if (var == AeroVar::AlphaDotHat) aero.uses_alpha_dot = true;
  };
  add(Coef::CL, CL0, AeroVar::One, true);
  add(Coef::CL, CLa, AeroVar::Alpha, true);
  add(Coef::CL, CLad, AeroVar::AlphaDotHat);
  add(Coef::CL, CLq, AeroVar::QHat);
  add(Coef::CL, CLde, AeroVar::Elevator);
  add(Coef::CD, CD0, AeroVar::One);
  add(Coef::CD, CDa, AeroVar::Alpha);
  add(Coef::CD, CDde, AeroVar::Elevator);
  add(Coef::Cm, Cma, AeroVar::Alpha);
  add(Coef::Cm, Cmad, AeroVar::AlphaDotHat);
  add(Coef::Cm, Cmq, AeroVar::QHat);
  add(Coef::Cm, Cmde, AeroVar::Elevator);
  add(Coef::CY, CYb, AeroVar::Beta);
  add(Coef::CY, CYp, AeroVar::PHat);
  add(Coef::CY, CYr, AeroVar::RHat);
  add(Coef::CY, CYda, AeroVar::Aileron);
  add(Coef::CY, CYdr, AeroVar::Rudder);
  add(Coef::Cl, Clb, AeroVar::Beta);
  add(Coef::Cl, Clp, AeroVar::PHat);
  add(Coef::Cl, Clr, AeroVar::RHat);
  add(Coef::Cl, Clda, AeroVar::Aileron);
  add(Coef::Cl, Cldr, AeroVar::Rudder);
  add(Coef::Cn, Cnb, AeroVar::Beta);
  add(Coef::Cn, Cnp, AeroVar::PHat);
  add(Coef::Cn, Cnr, AeroVar::RHat);
  add(Coef::Cn, Cnda, AeroVar::Aileron);
  add(Coef::Cn, Cndr, AeroVar::Rudder);
  sec.reject_unknown();
}

}  // namespace fdmkit

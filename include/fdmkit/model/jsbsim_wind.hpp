#pragma once
// FGWinds' steady wind by speed and direction (atmosphere/wind-mag-fps, atmosphere/psiw-rad) on a
// JSBSim aircraft's property array: the setters a script's <set> calls and the getters the frame
// writes. psiw is the direction the wind blows towards, from north; ft/s and rad as in JSBSim.
#include <cmath>

#include "fdmkit/model/jsbsim_model.hpp"

namespace fdmkit {

inline double jsbsim_wind_speed(const JsbsimModel& jm, const double* v) {
  const auto& w = jm.wind_slots;
  return std::sqrt(v[w[0]] * v[w[0]] + v[w[1]] * v[w[1]] + v[w[2]] * v[w[2]]);
}

// FGWinds::SetWindspeed: a calm wind becomes a north wind (and psiw 0); otherwise the horizontal
// wind of this speed along psiw, the vertical one dropped.
inline void jsbsim_set_wind_speed(const JsbsimModel& jm, double* v, double speed_fps) {
  const auto& w = jm.wind_slots;
  if (jsbsim_wind_speed(jm, v) == 0.0) {
    v[jm.wind_psi] = 0.0;
    v[w[0]] = speed_fps;
  } else {
    v[w[0]] = speed_fps * std::cos(v[jm.wind_psi]);
    v[w[1]] = speed_fps * std::sin(v[jm.wind_psi]);
    v[w[2]] = 0.0;
  }
  v[jm.wind_mag] = jsbsim_wind_speed(jm, v);
}

// FGWinds::SetWindPsi: the same speed towards the new direction (a calm wind stays calm, psiw 0).
inline void jsbsim_set_wind_psi(const JsbsimModel& jm, double* v, double psi_rad) {
  const double speed = jsbsim_wind_speed(jm, v);
  v[jm.wind_psi] = psi_rad;
  jsbsim_set_wind_speed(jm, v, speed);
}

// FGWinds::Run's getters: the speed, and psiw from the wind unless its north part is zero.
inline void jsbsim_wind_getters(const JsbsimModel& jm, double* v) {
  if (jm.wind_psi < 0 || jm.wind_mag < 0) return;
  const auto& w = jm.wind_slots;
  if (v[w[0]] != 0.0) {
    double psi = std::atan2(v[w[1]], v[w[0]]);
    if (psi < 0.0) psi += 2.0 * M_PI;
    v[jm.wind_psi] = psi;
  }
  v[jm.wind_mag] = jsbsim_wind_speed(jm, v);
}

}  // namespace fdmkit

#include "fdmkit/analysis/dead_reckoning.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fdmkit/io/error.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/nav/strapdown.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit {
namespace {

using units::kDegToRad;

const std::vector<std::string> kTruth = {"time_s", "lat_deg", "lon_deg", "alt_msl_m", "phi_deg", "theta_deg", "psi_deg"};
const std::vector<std::string> kControls = {"elevator_rad", "aileron_rad", "rudder_rad", "throttle_frac"};
const std::vector<std::string> kSensors = {"imu_fx_mps2", "imu_fy_mps2", "imu_fz_mps2", "imu_p_radps", "imu_q_radps",
                                           "imu_r_radps", "gps_time_s", "gps_lat_deg", "gps_lon_deg", "gps_alt_m",
                                           "gps_v_north_mps", "gps_v_east_mps", "gps_v_down_mps"};

// Column views of the log.
struct Columns {
  const std::vector<double>& t;
  const std::vector<double>& lat;
  const std::vector<double>& lon;
  const std::vector<double>& alt;
  const std::vector<double>& phi;
  const std::vector<double>& theta;
  const std::vector<double>& psi;

  Geodetic truth(std::size_t k) const { return {lat[k] * kDegToRad, lon[k] * kDegToRad, alt[k]}; }
};

// The row at time t (within half a row spacing), or none.
std::optional<std::size_t> row_at(const std::vector<double>& t, double time) {
  const auto it = std::lower_bound(t.begin(), t.end(), time);
  std::size_t best = static_cast<std::size_t>(it - t.begin());
  if (best == t.size() || (best > 0 && std::abs(t[best - 1] - time) < std::abs(t[best] - time))) --best;
  const double spacing = t.size() > 1 ? (t.back() - t.front()) / static_cast<double>(t.size() - 1) : 0.0;
  if (std::abs(t[best] - time) > 0.5 * spacing + 1e-9) return std::nullopt;
  return best;
}

// The flight model from `x0` with the recorded controls; geodetic positions at the log's rows.
std::vector<Geodetic> propagate_model(const FlightLog& log, const Scenario& flown, const InitialCondition& ic,
                                      std::size_t k0, std::size_t k2, const Vec3& wind_N) {
  const auto& t = log.column("time_s", "");
  Scenario s = flown;
  s.initial = ic;
  WindFieldSpec wind;
  wind.steady_N_mps = wind_N;  // the estimate only: no shear, gusts or turbulence are known
  s.env.wind = WindField(wind);
  s.duration = t[k2] - t[k0];
  s.output = {};
  s.sensors.reset();
  s.stop_below_alt_msl = -1e30;
  // Recorded channels replayed piecewise-linearly between rows; the others as the scenario flew them.
  s.inputs = InputSchedule();
  s.base_controls = Controls{};
  for (int c = 0; c < kControlCount; ++c) {
    const std::string name(kControlNames[static_cast<std::size_t>(c)]);
    Signal sig;
    sig.kind = SignalKind::PiecewiseLinear;
    for (std::size_t k = k0; k <= k2; ++k) {
      sig.times.push_back(t[k] - t[k0]);
      sig.values.push_back(log.has(name) ? log.column(name, "")[k]
                                         : flown.inputs.at(t[k], flown.base_controls)[static_cast<Control>(c)]);
    }
    if (sig.times.size() == 1) {
      sig.kind = SignalKind::Constant;
      sig.value = sig.values.front();
    }
    s.inputs.add(static_cast<Control>(c), std::move(sig));
  }
  Simulation sim(s);
  std::vector<Geodetic> out;
  for (std::size_t k = k0; k <= k2; ++k) {
    const StepStatus st = sim.run(t[k] - t[k0]);
    if (st == StepStatus::NonFiniteState)
      throw RunError(fmt::format("dead reckoning: the flight model diverged at t = {:.3f} s", t[k]));
    out.push_back(s.env.earth.geodetic(sim.state().r_I(), sim.time()));
  }
  return out;
}

}  // namespace

const std::vector<std::string>& dead_reckoning_columns() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = kTruth;
    v.insert(v.end(), kControls.begin(), kControls.end());
    v.insert(v.end(), kSensors.begin(), kSensors.end());
    return v;
  }();
  return all;
}

Vec3 ned_offset(const EarthModel& earth, const Geodetic& from, const Geodetic& to) {
  if (earth.shape == EarthShape::Flat) return earth.position_I(to, 0.0) - earth.position_I(from, 0.0);
  return R_EN(from.lat, from.lon).transpose() * (geodetic_to_ecef(to, earth.ellipsoid) - geodetic_to_ecef(from, earth.ellipsoid));
}

DeadReckoningResult dead_reckon(const FlightLog& log, const Scenario& scenario, const DeadReckoningOptions& opt) {
  log.require(dead_reckoning_columns(), "dead reckoning: truth, controls and sensor columns; run a scenario with [sensors]");
  const Columns c{log.column("time_s", ""), log.column("lat_deg", ""), log.column("lon_deg", ""),
                  log.column("alt_msl_m", ""), log.column("phi_deg", ""), log.column("theta_deg", ""),
                  log.column("psi_deg", "")};
  const auto& t = c.t;
  if (log.rows() < 2) throw ModelError(log.path(), 0, "", "expected at least two rows");
  if (!(opt.t1_s < opt.t2_s))
    throw ModelError("", 0, "--outage-s", fmt::format("expected T1 < T2, got {}, {}", opt.t1_s, opt.t2_s));
  if (opt.t1_s < t.front() || opt.t2_s > t.back() + 1e-9)
    throw ModelError("", 0, "--outage-s",
                     fmt::format("the outage {}..{} s is outside the flight in {} ({}..{} s)", opt.t1_s, opt.t2_s,
                                 log.path(), t.front(), t.back()));
  const std::size_t i1 = *row_at(t, opt.t1_s);
  const std::size_t i2 = *row_at(t, opt.t2_s);
  if (!(i1 < i2))
    throw ModelError("", 0, "--outage-s", "the outage is shorter than the CSV's row spacing");
  // The last good state: the GPS fix held at t1 (taken at or before it).
  const double fix_time = log.column("gps_time_s", "")[i1];
  const auto k0o = row_at(t, fix_time);
  if (!k0o || std::abs(t[*k0o] - fix_time) > 1e-6)
    throw ModelError(log.path(), 0, "gps_time_s", fmt::format("no row at the GPS fix time {} s", fix_time));
  const std::size_t k0 = *k0o;

  const EarthModel& earth = scenario.env.earth;
  const Geodetic g0{log.column("gps_lat_deg", "")[k0] * kDegToRad, log.column("gps_lon_deg", "")[k0] * kDegToRad,
                    log.column("gps_alt_m", "")[k0]};
  const Vec3 v0(log.column("gps_v_north_mps", "")[k0], log.column("gps_v_east_mps", "")[k0],
                log.column("gps_v_down_mps", "")[k0]);
  // Attitude from the truth at the fix (an attitude reference is assumed; its error is not modelled).
  const EulerAngles e0{c.phi[k0] * kDegToRad, c.theta[k0] * kDegToRad, c.psi[k0] * kDegToRad};
  const Vec3 w0(log.column("imu_p_radps", "")[k0], log.column("imu_q_radps", "")[k0], log.column("imu_r_radps", "")[k0]);

  // (a) the flight model.
  InitialCondition ic;
  ic.position = g0;
  ic.attitude_N = e0;
  ic.v_EB_N = v0;
  ic.w_B = w0;
  ic.rates_frame = RatesFrame::Inertial;  // gyros measure w_IB
  const std::vector<Geodetic> model = propagate_model(log, scenario, ic, k0, i2, opt.wind_estimate_N);

  // (b) strapdown in the local-level frame of the fix.
  StrapdownFrame frame;
  {
    const Vec3 r_I = earth.position_I(g0, 0.0);
    const Mat3 R_IN = earth.R_IN(g0, 0.0);
    const Vec3 w = earth.omega_IE_I();
    frame.g_N = R_IN.transpose() * (earth.gravitation_I(r_I, 0.0, g0) - w.cross(w.cross(r_I)));
    frame.w_IE_N = R_IN.transpose() * w;
  }
  std::vector<double> times;
  std::vector<ImuSample> imu;
  const auto& fx = log.column("imu_fx_mps2", ""), &fy = log.column("imu_fy_mps2", ""), &fz = log.column("imu_fz_mps2", "");
  const auto& p = log.column("imu_p_radps", ""), &q = log.column("imu_q_radps", ""), &r = log.column("imu_r_radps", "");
  for (std::size_t k = k0; k <= i2; ++k) {
    times.push_back(t[k]);
    imu.push_back({Vec3(fx[k], fy[k], fz[k]), Vec3(p[k], q[k], r[k])});
  }
  const std::vector<InertialState> ins = strapdown({Vec3::Zero(), v0, quat_from_euler(e0)}, times, imu, frame);

  DeadReckoningResult res;
  res.t1_s = t[i1];
  res.t2_s = t[i2];
  res.start_s = t[k0];
  for (std::size_t k = k0; k <= i2; ++k) {
    const Geodetic truth = c.truth(k);
    const Vec3 e_model = ned_offset(earth, truth, model[k - k0]);
    const Vec3 e_imu = ins[k - k0].p_N - ned_offset(earth, g0, truth);
    DeadReckoningError e;
    e.time_s = t[k];
    e.model_horizontal_m = std::hypot(e_model.x(), e_model.y());
    e.model_vertical_m = -e_model.z();
    e.imu_horizontal_m = std::hypot(e_imu.x(), e_imu.y());
    e.imu_vertical_m = -e_imu.z();
    res.series.push_back(e);
    if (k >= i1) {
      res.max_model_horizontal_m = std::max(res.max_model_horizontal_m, e.model_horizontal_m);
      res.max_imu_horizontal_m = std::max(res.max_imu_horizontal_m, e.imu_horizontal_m);
    }
  }
  res.at_t2 = res.series.back();
  const double step = opt.report_interval_s > 0.0 ? opt.report_interval_s : 1.0;
  for (int n = 0;; ++n) {
    const double tn = res.t1_s + n * step;
    if (tn > res.t2_s - 1e-9) break;
    if (auto k = row_at(t, tn)) res.table.push_back(res.series[*k - k0]);
  }
  res.table.push_back(res.at_t2);
  return res;
}

}  // namespace fdmkit

// FGPropulsion::Run, FGTurbine::Calculate and FGPropulsion::ConsumeFuel on the property array.
// The turbine's members live in property slots (JsbsimTurbine names them); each phase function
// below follows FGTurbine's of the same name.
#include "fdmkit/dynamics/jsbsim_propulsion.hpp"
#include "fdmkit/dynamics/jsbsim_piston.hpp"

#include <algorithm>
#include <cmath>

namespace fdmkit {
namespace {

using Phase = JsbTurbinePhase;

// FGTurbine::Seek: toward target at accel (rising) or decel (falling) per second, not beyond it.
double seek(double v, double target, double accel, double decel, double dt) {
  if (v > target) return std::max(v - dt * decel, target);
  if (v < target) return std::min(v + dt * accel, target);
  return v;
}

// The turbine's members for one Calculate, loaded from and stored to the property slots.
struct Turbine {
  const JsbsimTurbine& t;
  const JsbsimEngine& e;
  double* v;
  const JsbEngineAir& air;
  double dt;

  double throttle = 0.0, augment_cmd = 0.0;
  Phase phase = Phase::Off;
  bool running = false, starved = false, starter = false, cutoff = true, stalled = false, seized = false,
       augmentation = false;
  double n1 = 0.0, n2 = 0.0, n2norm = 0.0, ff_pph = 0.0, egt = 0.0, oil_t = 0.0, oil_p = 0.0, nozzle = 1.0, epr = 1.0,
         tsfc_c = 0.0, bleed = 0.0, n1_factor = 0.0, n2_factor = 0.0;

  static bool on(double x) { return x > 0.0; }
  void load() {
    phase = static_cast<Phase>(static_cast<int>(v[t.phase]));
    running = on(v[e.running]);
    starved = on(v[e.starved]);
    starter = on(v[t.starter]);
    cutoff = on(v[t.cutoff]);
    stalled = on(v[t.stalled]);
    seized = on(v[t.seized]);
    augmentation = on(v[t.augmentation]);
    n1 = v[t.n1], n2 = v[t.n2], n2norm = v[t.n2norm], ff_pph = v[t.fuel_flow_pph], egt = v[t.egt_degc];
    oil_t = v[t.oil_temp_degk], oil_p = v[t.oil_pressure_psi], nozzle = v[t.nozzle_pos], epr = v[t.epr];
    tsfc_c = v[t.tsfc_corrected], bleed = v[t.bleed];
    n1_factor = v[t.max_n1] - t.idle_n1;
    n2_factor = v[t.max_n2] - t.idle_n2;
  }
  void store() const {
    v[t.phase] = static_cast<double>(static_cast<int>(phase));
    v[e.running] = running ? 1.0 : 0.0;
    v[t.starter] = starter ? 1.0 : 0.0;
    v[t.cutoff] = cutoff ? 1.0 : 0.0;
    v[t.stalled] = stalled ? 1.0 : 0.0;
    v[t.seized] = seized ? 1.0 : 0.0;
    v[t.augmentation] = augmentation ? 1.0 : 0.0;
    v[t.n1] = n1, v[t.n2] = n2, v[t.n2norm] = n2norm, v[t.fuel_flow_pph] = ff_pph, v[t.egt_degc] = egt;
    v[t.oil_temp_degk] = oil_t, v[t.oil_pressure_psi] = oil_p, v[t.nozzle_pos] = nozzle, v[t.epr] = epr;
    v[t.tsfc_corrected] = tsfc_c;
  }

  double sk(double x, double target, double accel, double decel) const { return seek(x, target, accel, decel, dt); }
  // FGSpoolUp: the spool rate falls at low N2 and in thin air.
  double spool(double delay, int slot) const {
    if (slot >= 0) return v[slot];
    const double n = std::min(1.0, n2norm + 0.1);
    return delay / (1.0 + 3.0 * (1.0 - n) * (1.0 - n) * (1.0 - n) + (1.0 - air.density_ratio));
  }
  double tsfc() const {  // FGSimplifiedTSFC
    if (t.tsfc_slot >= 0) return v[t.tsfc_slot];
    return t.tsfc * std::sqrt(air.temperature_R / 389.7) * (0.84 + (1.0 - n2norm) * (1.0 - n2norm));
  }
  double atsfc() const { return t.atsfc_slot >= 0 ? v[t.atsfc_slot] : t.atsfc; }
  double idle_lookup() const { return v[t.idle_thrust_slot]; }
  double mil_lookup() const { return v[t.mil_thrust_slot]; }
  double aug_lookup() const { return t.aug_thrust_slot >= 0 ? v[t.aug_thrust_slot] : 0.0; }

  double off() {
    running = false;
    ff_pph = sk(ff_pph, 0.0, 1000.0, 10000.0);
    const double q = t.disable_windmill ? 0.0 : air.qbar_psf;
    const double extra = t.disable_windmill ? 0.0 : 0.1;
    n1 = sk(n1, q / 10.0, n1 / 2.0 + extra, n1 / t.n1_spindown);
    n2 = sk(n2, q / 15.0, n2 / 2.0 + extra, n2 / t.n2_spindown);
    egt = sk(egt, air.tat_c, 11.7, 7.3);
    oil_t = sk(oil_t, air.tat_c + 273.0, 0.2, 0.2);
    oil_p = n2 * 0.62;
    nozzle = sk(nozzle, 1.0, 0.8, 0.8);
    epr = sk(epr, 1.0, 0.2, 0.2);
    augmentation = false;
    return 0.0;
  }

  double run() {
    const double idlethrust = t.milthrust_lbs * idle_lookup();
    const double milthrust = (t.milthrust_lbs - idlethrust) * mil_lookup();
    running = true;
    starter = false;
    n2 = sk(n2, t.idle_n2 + throttle * n2_factor, spool(t.n2_up_delay, t.n2_up_slot), spool(t.n2_down_delay, t.n2_down_slot));
    n1 = sk(n1, t.idle_n1 + throttle * n1_factor, spool(t.n1_up_delay, t.n1_up_slot), spool(t.n1_down_delay, t.n1_down_slot));
    n2norm = (n2 - t.idle_n2) / n2_factor;
    double thrust = idlethrust + milthrust * n2norm * n2norm;
    egt = air.tat_c + 363.1 + throttle * 357.1;
    oil_p = n2 * 0.62;
    oil_t = sk(oil_t, 366.0, 1.2, 0.1);
    if (!augmentation) {
      tsfc_c = tsfc();
      ff_pph = std::max(sk(ff_pph, thrust * tsfc_c, 1000.0, 10000.0), t.idle_ff_pph);
      nozzle = sk(nozzle, 1.0 - n2norm, 0.8, 0.8);
      thrust *= 1.0 - bleed;
      epr = 1.0 + thrust / t.milthrust_lbs;
    }
    if (t.augmethod == 1) augmentation = throttle > 0.99 && n2 > 97.0;
    if (t.augmented == 1 && augmentation && t.augmethod < 2) {
      thrust = aug_lookup() * t.maxthrust_lbs;
      ff_pph = sk(ff_pph, thrust * atsfc(), 5000.0, 10000.0);
      nozzle = sk(nozzle, 1.0, 0.8, 0.8);
    }
    if (t.augmethod == 2) {
      if (augment_cmd > 0.0) {
        augmentation = true;
        thrust += (t.maxthrust_lbs * aug_lookup() - thrust) * std::min(augment_cmd, 1.0);
        ff_pph = sk(ff_pph, thrust * atsfc(), 5000.0, 10000.0);
        nozzle = sk(nozzle, 1.0, 0.8, 0.8);
      } else {
        augmentation = false;
      }
    }
    if (cutoff || starved) phase = Phase::Off;
    return thrust;
  }

  double spin_up() {
    running = false;
    ff_pph = 0.0;
    n2 = sk(n2, t.ignition_n2, t.n2_spinup, n2 / 2.0);
    n1 = sk(n1, t.ignition_n1, t.n1_spinup, n1 / 2.0);
    egt = sk(egt, air.tat_c, 11.7, 7.3);
    oil_p = n2 * 0.62;
    oil_t = sk(oil_t, air.tat_c + 273.0, 0.2, 0.2);
    epr = 1.0;
    nozzle = 1.0;
    if (!starter) phase = Phase::Off;
    return 0.0;
  }

  double start() {
    if (n2 > 15.0 && !starved) {  // a start needs 15 % N2
      if (n2 < t.idle_n2) {
        n2 = sk(n2, t.idle_n2, t.n2_start_rate, n2 / 2.0);
        n1 = sk(n1, t.idle_n1, t.n1_start_rate, n1 / 2.0);
        egt = sk(egt, air.tat_c + 363.1, 21.3, 7.3);
        ff_pph = t.idle_ff_pph * n2 / t.idle_n2;
        oil_p = n2 * 0.62;
        if (!starter && air.qbar_psf < 30.0) phase = Phase::Off;  // an aborted start
      } else {
        phase = Phase::Run;
        running = true;
        starter = false;
      }
    } else {
      phase = Phase::Off;
      starter = false;
    }
    return 0.0;
  }

  double stall() {
    egt = air.tat_c + 903.14;
    ff_pph = t.idle_ff_pph;
    n1 = sk(n1, air.qbar_psf / 10.0, 0.0, n1 / 10.0);
    n2 = sk(n2, air.qbar_psf / 15.0, 0.0, n2 / 10.0);
    if (throttle < 0.01) {  // idle clears the stall
      phase = Phase::Run;
      stalled = false;
    }
    return 0.0;
  }

  double seize() {
    n2 = 0.0;
    n1 = sk(n1, air.qbar_psf / 20.0, 0.0, n1 / 15.0);
    ff_pph = cutoff ? 0.0 : t.idle_ff_pph;
    oil_p = 0.0;
    oil_t = sk(oil_t, air.tat_c + 273.0, 0.0, 0.2);
    running = false;
    return 0.0;
  }

  // FGTurbine::Calculate up to the thruster: the engine's thrust, lbs.
  double calculate() {
    throttle = e.throttle_pos >= 0 ? v[e.throttle_pos] : 0.0;
    augment_cmd = 0.0;
    if (throttle > 1.0) {
      augment_cmd = throttle - 1.0;
      throttle -= augment_cmd;
    }
    if (phase == Phase::Trim && dt > 0.0) {
      if (running && !starved) {  // a running engine leaves the trim at its steady state
        phase = Phase::Run;
        n2 = t.idle_n2 + throttle * n2_factor;
        n1 = t.idle_n1 + throttle * n1_factor;
        oil_t = 366.0;
        cutoff = false;
      } else {
        phase = Phase::Off;
        cutoff = true;
        egt = air.tat_c;
      }
    }
    if (!running && cutoff && starter && phase == Phase::Off) phase = Phase::SpinUp;
    if ((starter || air.qbar_psf > 30.0) && !running && !cutoff && n2 > 15.0) phase = Phase::Start;
    if (cutoff && phase != Phase::SpinUp) phase = Phase::Off;
    if (dt == 0.0) phase = Phase::Trim;
    if (starved) phase = Phase::Off;
    if (stalled) phase = Phase::Stall;
    if (seized) phase = Phase::Seize;
    switch (phase) {
      case Phase::Off: return off();
      case Phase::Run: return run();
      case Phase::SpinUp: return spin_up();
      case Phase::Start: return start();
      case Phase::Stall: return stall();
      case Phase::Seize: return seize();
      case Phase::Trim: return trim();
    }
    return off();
  }

  double trim() const {  // FGTurbine::Trim: the steady thrust of the throttle, N2 unchanged
    const double idlethrust = t.milthrust_lbs * idle_lookup();
    const double milthrust = (t.milthrust_lbs - idlethrust) * mil_lookup();
    const double nn = throttle;  // (N2 - idle) / factor at the steady N2
    double thrust = (idlethrust + milthrust * nn * nn) * (1.0 - bleed);
    bool aug = augmentation;
    if (t.augmethod == 1) aug = throttle > 0.99 && t.idle_n2 + throttle * n2_factor > 97.0;
    if (t.augmented == 1 && aug && t.augmethod < 2) thrust = t.maxthrust_lbs * aug_lookup();
    if (t.augmethod == 2 && augment_cmd > 0.0) thrust += (t.maxthrust_lbs * aug_lookup() - thrust) * std::min(augment_cmd, 1.0);
    return thrust;
  }
};

// FGThruster::Calculate (direct) and FGNozzle::Calculate.
double thruster_thrust(const JsbsimEngine& e, const double* v, const JsbEngineAir& air, double engine_thrust) {
  switch (e.thruster) {
    case JsbThrusterKind::Direct: return std::cos(v[e.reverser_rad]) * engine_thrust;
    case JsbThrusterKind::Nozzle: return std::max(0.0, engine_thrust - air.pressure_psf * e.nozzle_area_ft2);
    case JsbThrusterKind::Propeller: return engine_thrust;  // the propeller's own (jsbsim_piston_propeller_step)
  }
  return engine_thrust;
}

// FGPropulsion::ConsumeFuel: the feed tanks of the lowest priority that hold usable fuel share the
// engine's need equally; none: the engine is starved. A rocket draws its oxidiser the same way from
// its OXIDIZER feeds, and starves when it has such feeds and all are empty. fuel_need returns the
// fuel flow (pps) and sets the oxidiser's; it runs only when the engine is fed (FGRocket's
// CalcFuelNeed and CalcOxidizerNeed are not called for a starved engine).
template <class Need>
void consume_fuel(const JsbsimPropulsion& p, const JsbsimEngine& e, double* v, const Need& fuel_need, double dt) {
  struct Feeds { int best = 0, count = 0; bool any = false; };
  const auto feeds = [&](bool oxidizer) {
    Feeds r;
    for (int tank : e.feeds) {
      const JsbsimTank& k = p.tanks[static_cast<std::size_t>(tank)];
      const int pr = static_cast<int>(v[k.priority]);
      if (pr <= 0 || k.oxidizer != oxidizer) continue;
      r.any = true;
      if (!(v[k.contents] > k.unusable(v))) continue;
      if (r.count == 0 || pr < r.best) { r.best = pr; r.count = 1; }
      else if (pr == r.best) ++r.count;
    }
    return r;
  };
  const auto drain = [&](const Feeds& f, bool oxidizer, double burn) {
    const double per_tank = burn / f.count;
    for (int tank : e.feeds) {
      const JsbsimTank& k = p.tanks[static_cast<std::size_t>(tank)];
      const double unusable = k.unusable(v);
      if (static_cast<int>(v[k.priority]) != f.best || k.oxidizer != oxidizer || !(v[k.contents] > unusable)) continue;
      double& c = v[k.contents];
      c = c - per_tank >= unusable ? c - per_tank : std::min(c, unusable);  // FGTank::Drain
    }
  };
  const bool rocket = e.kind == JsbEngineKind::Rocket;
  const Feeds fuel = feeds(false);
  const Feeds oxi = rocket ? feeds(true) : Feeds{};
  const bool starved = fuel.count == 0 || (oxi.any && oxi.count == 0);
  v[e.starved] = starved ? 1.0 : 0.0;
  if (starved) return;
  double oxidizer_pps = 0.0;
  const double fuel_flow_pps = fuel_need(oxidizer_pps);
  v[e.fuel_flow_pps] = fuel_flow_pps;
  v[e.fuel_flow_gph] = fuel_flow_pps * 3600.0 / p.fuel_density_lbs_per_gal;
  const double burn = fuel_flow_pps * dt;
  v[e.fuel_used_lbs] += burn;
  drain(fuel, false, burn);
  if (rocket && oxi.count > 0) drain(oxi, true, oxidizer_pps * dt);
}

// FGRocket::Calculate up to the thruster: the vacuum thrust, lbs, from the propellant the last
// frame's draw expended (liquid) or the propellant burnt so far (solid, its thrust table).
double rocket_vacuum_thrust(const JsbsimRocket& r, const JsbsimEngine& e, double* v, double dt) {
  const double throttle = e.throttle_pos >= 0 ? v[e.throttle_pos] : 0.0;
  const bool starved = v[e.starved] > 0.0;
  const double flow = (v[r.fuel_expended] + v[r.oxidizer_expended]) / dt;
  v[r.propellant_burnt] += v[r.fuel_expended] + v[r.oxidizer_expended];
  if (r.isp_function >= 0) v[r.isp] = v[r.isp_function];
  double vac = 0.0;
  if (r.solid()) {
    if ((throttle == 1.0 || v[r.burn_time] > 0.0) && !starved) {  // lit at full throttle, burns to the end
      vac = jsbsim_curve(r.thrust_table, v[r.propellant_burnt]) * (1.0 + v[r.thrust_variation]) * (1.0 + v[r.isp_variation]);
      if (v[r.burn_time] <= r.buildup_s && r.buildup_s > 0.0) vac *= std::sin(v[r.burn_time] / r.buildup_s * M_PI / 2.0);
      v[r.burn_time] += dt;
    }
  } else if (throttle < r.min_throttle || starved) {
    v[r.pct_power] = 0.0;
    v[r.flameout] = 1.0;
  } else {
    v[r.pct_power] = throttle;
    v[r.flameout] = 0.0;
    vac = v[r.isp] * flow;
  }
  v[r.vac_thrust] = vac;
  return vac;
}

// FGRocket::CalcFuelNeed and CalcOxidizerNeed: the fuel flow, pps; the oxidiser's into oxidizer_pps.
double rocket_fuel_need(const JsbsimRocket& r, double* v, double dt, double& oxidizer_pps) {
  const double mxr = v[r.mixture_ratio];
  double fuel = 0.0;
  if (r.solid()) fuel = v[r.vac_thrust] / v[r.isp] / (1.0 + v[r.isp_variation]);
  else fuel = r.prop_flow_max_pps / (1.0 + mxr) * v[r.pct_power];
  oxidizer_pps = r.prop_flow_max_pps * mxr / (1.0 + mxr) * v[r.pct_power];
  v[r.fuel_expended] = fuel * dt;
  v[r.oxidizer_expended] = oxidizer_pps * dt;
  v[r.oxi_flow_pps] = oxidizer_pps;
  return fuel;
}

// FGTurbine::InitRunning (propulsion/set-running): running at the steady state of the throttle.
void init_running(const JsbsimTurbine& t, const JsbsimEngine& e, double* v) {
  v[e.running] = 1.0;
  v[t.cutoff] = 0.0;
  v[t.phase] = static_cast<double>(static_cast<int>(Phase::Run));
  const double thr = std::min(e.throttle_pos >= 0 ? v[e.throttle_pos] : 0.0, 1.0);
  v[t.n2] = t.idle_n2 + thr * (v[t.max_n2] - t.idle_n2);
  v[t.n1] = t.idle_n1 + thr * (v[t.max_n1] - t.idle_n1);
}

JsbsimTurbineOutput turbine_frame(const JsbsimTurbine& t, const JsbsimEngine& e, double* v, const JsbEngineAir& air, double dt) {
  Turbine s{t, e, v, air, dt};
  s.load();
  const double engine_thrust = s.calculate();
  s.store();
  JsbsimTurbineOutput out;
  out.thrust_lbs = thruster_thrust(e, v, air, engine_thrust);
  out.fuel_flow_pps = s.ff_pph / 3600.0;
  return out;
}

}  // namespace

JsbsimTurbineOutput jsbsim_turbine_step(const JsbsimTurbine& t, const JsbsimEngine& e, double* v,
                                        const JsbEngineAir& air, double dt_s, bool trimming) {
  if (!trimming) return turbine_frame(t, e, v, air, dt_s);
  // FGPropulsion::GetSteadyState: half-second frames until the thrust stops changing.
  JsbsimTurbineOutput out, last;
  int steady = 0;
  for (int j = 0; j < 6000 && steady <= 120; ++j) {
    out = turbine_frame(t, e, v, air, 0.5);
    steady = std::abs(out.thrust_lbs - last.thrust_lbs) < 1e-4 ? steady + 1 : 0;
    last = out;
  }
  return out;
}

void jsbsim_engine_positions(const JsbsimPropulsion& p, double* v) {
  for (const auto& c : p.fcs_copies) v[c[1]] = v[c[0]];
}

namespace {
// The air's speed into a propeller disc along its axis (FGPropeller's in-flow: the velocity of the
// thruster's location relative to the air, in thruster axes), ft/s.
double inflow_fps(const JsbsimEngine& e, const JsbEngineAir& air) {
  const Vec3 v_B = air.v_air_B + air.w_air_B.cross(e.location_B - air.cg_B);
  return (e.R_BT.transpose() * v_B).x() / 0.3048;
}
}  // namespace

void jsbsim_propulsion_frame(const JsbsimPropulsion& p, double* v, const JsbEngineAir& air, bool redo_frame, bool trimming) {
  const std::size_t n = p.state_slots.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int s = p.state_slots[k];
    if (redo_frame) {
      if (v[s] == v[p.after_slots[k]]) v[s] = v[p.before_slots[k]];  // unless the script wrote it
    } else {
      v[p.before_slots[k]] = v[s];
    }
  }
  // Global commands written since the last frame go to every engine (FGPropulsion's setters).
  const bool starter_written = v[p.starter_cmd] != v[p.starter_applied];
  const bool cutoff_written = v[p.cutoff_cmd] != v[p.cutoff_applied];
  const double set_running = v[p.set_running];
  for (std::size_t i = 0; i < p.engines.size(); ++i) {
    const JsbsimEngine& e = p.engines[i];
    if (e.kind == JsbEngineKind::Turboprop) {  // its set-running is handled in its step
      const auto& st = p.turboprops[static_cast<std::size_t>(e.index)].engine.state;
      if (starter_written) v[st.starter] = v[p.starter_cmd] != 0.0 ? 1.0 : 0.0;
      if (cutoff_written) v[st.cutoff] = v[p.cutoff_cmd] != 0.0 ? 1.0 : 0.0;
    }
    if (e.kind != JsbEngineKind::Turbine) continue;
    const JsbsimTurbine& t = p.turbines[static_cast<std::size_t>(e.index)];
    if (starter_written) v[t.starter] = v[p.starter_cmd] != 0.0 ? 1.0 : 0.0;
    if (cutoff_written) v[t.cutoff] = v[p.cutoff_cmd] != 0.0 ? 1.0 : 0.0;
    if (set_running != v[p.set_running_applied] && (set_running == -1.0 || set_running == static_cast<double>(i)))
      init_running(t, e, v);
  }
  bool all_starter = !p.engines.empty(), all_cutoff = !p.engines.empty();
  for (const JsbsimEngine& e : p.engines) {
    JsbsimTurbineOutput out;
    switch (e.kind) {
      case JsbEngineKind::Turbine: {
        const JsbsimTurbine& t = p.turbines[static_cast<std::size_t>(e.index)];
        out = jsbsim_turbine_step(t, e, v, air, p.dt_s, trimming);
        if (e.turbine_propeller >= 0) {  // FGTurbine's thrust is the propeller's power, ft lbs/s
          const JsbsimPropeller& pr = p.turbine_propellers[static_cast<std::size_t>(e.turbine_propeller)];
          const double hp = out.thrust_lbs / 550.0;
          JsbsimThrusterOutput o = jsbsim_propeller_frame(pr, v, hp, inflow_fps(e, air), p.dt_s);
          if (trimming) {  // the propeller's own steady state at that power (FGPropulsion::GetSteadyState)
            double last = -1.0;
            for (int j = 0, steady = 0; j < 6000 && steady <= 120; ++j) {
              o = jsbsim_propeller_frame(pr, v, hp, inflow_fps(e, air), 0.5);
              steady = std::abs(o.thrust_lbs - last) < 1e-4 ? steady + 1 : 0;
              last = o.thrust_lbs;
            }
          }
          out.thrust_lbs = o.thrust_lbs;
          out.torque_lbsft = o.torque_lbsft;
        }
        all_starter = all_starter && v[t.starter] > 0.0;
        all_cutoff = all_cutoff && v[t.cutoff] > 0.0;
        break;
      }
      case JsbEngineKind::Piston: {
        const JsbsimPistonPropeller& u = p.pistons[static_cast<std::size_t>(e.index)];
        const JsbsimThrusterOutput o = jsbsim_piston_propeller_step(u, v, inflow_fps(e, air), v[e.starved] == 0.0,
                                                                    p.dt_s, trimming);
        out = {o.thrust_lbs, o.torque_lbsft, o.fuel_flow_pps};
        all_starter = all_starter && v[u.engine.in.starter_cmd] > 0.0;
        all_cutoff = false;  // FGPiston has no cutoff
        break;
      }
      case JsbEngineKind::Turboprop: {
        const JsbsimTurbopropPropeller& u = p.turboprops[static_cast<std::size_t>(e.index)];
        const JsbsimThrusterOutput o = jsbsim_turboprop_propeller_step(u, v, inflow_fps(e, air), air.qbar_psf, air.tat_c,
                                                                       v[e.starved] > 0.0, p.dt_s, trimming);
        out = {o.thrust_lbs, o.torque_lbsft, o.fuel_flow_pps};
        all_starter = all_starter && v[u.engine.state.starter] > 0.0;
        all_cutoff = all_cutoff && v[u.engine.state.cutoff] > 0.0;
        break;
      }
      case JsbEngineKind::Rocket: {
        // No steady state to settle to while trimming: a rocket's thrust is its propellant's.
        const JsbsimRocket& r = p.rockets[static_cast<std::size_t>(e.index)];
        const double vac = trimming ? v[r.vac_thrust] : rocket_vacuum_thrust(r, e, v, p.dt_s);
        out.thrust_lbs = thruster_thrust(e, v, air, vac);
        if (!trimming) {
          v[r.total_impulse] += out.thrust_lbs * p.dt_s;
          v[r.vac_impulse] += vac * p.dt_s;
        }
        all_starter = all_cutoff = false;
        break;
      }
      case JsbEngineKind::Electric: {
        const JsbsimElectricPropeller& u = p.electrics[static_cast<std::size_t>(e.index)];
        const JsbsimThrusterOutput o = jsbsim_electric_propeller_step(u, v, inflow_fps(e, air), p.dt_s, trimming);
        out = {o.thrust_lbs, o.torque_lbsft, o.fuel_flow_pps};
        all_starter = all_cutoff = false;
        break;
      }
    }
    v[e.thrust_lbs] = out.thrust_lbs;
    v[e.torque_lbsft] = out.torque_lbsft;
    if (trimming) continue;  // FGPropulsion: no burn while trimming
    if (e.kind == JsbEngineKind::Rocket) {
      const JsbsimRocket& r = p.rockets[static_cast<std::size_t>(e.index)];
      consume_fuel(p, e, v, [&](double& oxi) { return rocket_fuel_need(r, v, p.dt_s, oxi); }, p.dt_s);
    } else {
      consume_fuel(p, e, v, [&](double&) { return out.fuel_flow_pps; }, p.dt_s);
    }
  }
  // propulsion/set-running is write-only: ready for the next write (the propeller engines have
  // seen this frame's value in their step).
  v[p.set_running] = v[p.set_running_applied];
  // The getters of the global commands: every engine's flag.
  v[p.starter_cmd] = v[p.starter_applied] = all_starter ? 1.0 : 0.0;
  v[p.cutoff_cmd] = v[p.cutoff_applied] = all_cutoff ? 1.0 : 0.0;
  double total = 0.0, oxidizer = 0.0;
  for (const JsbsimTank& k : p.tanks) {
    v[k.pct_full] = 100.0 * v[k.contents] / k.capacity_lbs;
    (k.oxidizer ? oxidizer : total) += v[k.contents];
  }
  v[p.total_fuel_lbs] = total;
  if (p.total_oxidizer_lbs >= 0) v[p.total_oxidizer_lbs] = oxidizer;
  for (std::size_t k = 0; k < n; ++k) v[p.after_slots[k]] = v[p.state_slots[k]];
}

}  // namespace fdmkit

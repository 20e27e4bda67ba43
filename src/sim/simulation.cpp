#include "fdmkit/sim/simulation.hpp"

#include "fdmkit/dynamics/actuators.hpp"
#include "fdmkit/dynamics/daveml_eval.hpp"
#include "fdmkit/dynamics/mass_state.hpp"
#include "fdmkit/dynamics/substates.hpp"
#include "fdmkit/dynamics/propulsion.hpp"
#include "fdmkit/env/geodesy.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/sim/output_channels.hpp"

#include <algorithm>
#include <cmath>

namespace fdmkit {

State initial_state(const EarthModel& earth, const InitialCondition& ic) {
  State x;
  const double t0 = 0.0;
  const Vec3 r_I = earth.position_I(ic.position, t0);
  const Mat3 R_IN = earth.R_IN(ic.position, t0);
  const Quat q_NB = quat_from_euler(ic.attitude_N);
  const Quat q_IB = Quat(R_IN) * q_NB;
  const Vec3 omega_IE_I = earth.omega_IE_I();
  x.r_I() = r_I;
  x.v_IB_I() = R_IN * ic.v_EB_N + omega_IE_I.cross(r_I);
  x.set_q_IB(q_IB.normalized());
  x.normalize_attitude();
  // w_IB = w_IE + w_EN + w_NB: the transport rate w_EN follows from the velocity over the
  // ellipsoid (zero on a flat Earth).
  const Mat3 R_BI = q_IB.toRotationMatrix().transpose();
  Vec3 w_EN_N = Vec3::Zero();
  if (earth.shape != EarthShape::Flat) {
    const double lat = ic.position.lat, h = ic.position.alt;
    const bool ell = earth.shape == EarthShape::Ellipsoid;
    const double RM = ell ? meridian_radius(lat, earth.ellipsoid) : earth.ellipsoid.a;
    const double RN = ell ? prime_vertical_radius(lat, earth.ellipsoid) : earth.ellipsoid.a;
    const Vec3& v = ic.v_EB_N;
    w_EN_N = Vec3(v.y() / (RN + h), -v.x() / (RM + h), -v.y() * std::tan(lat) / (RN + h));
  }
  switch (ic.rates_frame) {
    case RatesFrame::Inertial: x.w_IB_B() = ic.w_B; break;
    case RatesFrame::Earth: x.w_IB_B() = ic.w_B + R_BI * omega_IE_I; break;
    case RatesFrame::Ned: x.w_IB_B() = ic.w_B + R_BI * (omega_IE_I + R_IN * w_EN_N); break;
  }
  return x;
}

Simulation::Simulation(const Scenario& s)
    : model_(s.aircraft),
      env_(s.env),
      inputs_(s.inputs),
      base_controls_(s.base_controls),
      initial_(initial_state(s.env.earth, s.initial)),
      state_(initial_),
      integrator_(s.integrator, s.tolerance),
      dt_(s.dt),
      stop_alt_(s.stop_below_alt_msl),
      ground_alt_(s.ground_alt_msl),
      turbulence_stream_(s.turbulence_stream),
      failures_(s.failures) {
  // An unsolved [trim] would silently start the run untrimmed.
  if (s.trim_request && !s.trim)
    throw RunError(s.source_file + ": [trim]: the trim is not solved; call prepare(scenario) (analysis/prepare.hpp) "
                   "before simulating");
  env_.ground_alt_msl = s.ground_alt_msl;  // the Scenario's ground is the gear's ground plane
  if (const auto& spec = env_.wind.turbulence()) {
    const double span = spec->wingspan_m.value_or(model_->reference.span);
    turbulence_.emplace(*spec, span);
    turbulence_state_ = turbulence_->initial_state(turbulence_stream_);
  }
  // A run starts with full initial fuel, the actuators at their first commands and the engines
  // spooled to the first throttle (a scenario that begins in flight begins in equilibrium).
  initialize_substates(*model_, initial_);
  settle_substates(*model_, env_, 0.0, inputs_.at(0.0, base_controls_), initial_);
  // The initial state carries the control law's first commands (the t = 0 outputs use them).
  if (model_->daveml) daveml_sample_control_law(*model_, env_, inputs_.at(0.0, base_controls_), 0.0, scratch_, initial_);
  state_ = initial_;
  before_ = initial_;
  integrator_.prepare(state_);
  ws_.ev.size_for(*model_);
  scratch_.scratch.size_for(*model_);
  // The start point, for failure triggers on x_north_m and the like (as the CSV recorder does).
  if (env_.earth.shape == EarthShape::Flat) {
    r_E0_ = state_.r_I();
  } else {
    const Geodetic g = env_.earth.geodetic(state_.r_I(), 0.0);
    r_E0_ = env_.earth.R_IE(0.0).transpose() * state_.r_I();
    R_NE0_ = R_EN(g.lat, g.lon).transpose();
  }
  check_failures();
  count_saturation_.fill(true);
  if (model_->daveml && model_->daveml->control)
    for (const DaveOutputBinding& o : model_->daveml->control->outputs)
      if (o.target == DaveTarget::Control) count_saturation_[static_cast<std::size_t>(o.control)] = false;
  checkpoints_.assign(2 * kCheckpointLevels, Checkpoint{-1, state_});
  take_checkpoints();
}

void Simulation::take_checkpoints() {
  // Level k at every multiple of 2^k: the previous one moves down (a swap: nothing allocated).
  for (int k = 0; k < kCheckpointLevels; ++k) {
    if (steps_ % (std::int64_t{1} << k) != 0) break;
    Checkpoint& cur = checkpoints_[static_cast<std::size_t>(2 * k)];
    Checkpoint& prev = checkpoints_[static_cast<std::size_t>(2 * k + 1)];
    std::swap(cur, prev);
    cur.steps = steps_;
    cur.state = state_;
  }
}

std::vector<std::pair<std::int64_t, const State*>> Simulation::checkpoints() const {
  std::vector<std::pair<std::int64_t, const State*>> out;
  for (const Checkpoint& c : checkpoints_)
    if (c.steps >= 0 && c.steps <= steps_) out.emplace_back(c.steps, &c.state);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  out.erase(std::unique(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
            out.end());
  return out;
}

bool Simulation::fail_engine(int engine, EngineFailure kind) {
  if (engine < 0 || engine >= static_cast<int>(model_->engines.size())) return false;
  double* latch = engine_latch(*model_, state_, engine);
  const EngineFailure now = engine_failure_of(*model_, state_, engine);
  if (static_cast<int>(kind) <= static_cast<int>(now)) return true;  // already as bad
  // A stuck throttle holds the lever where it is now (or where an earlier stuck failure held it).
  if (now == EngineFailure::None) latch[kLatchHeldThrottle] = controls()[Control::Throttle];
  latch[kLatchFailure] = static_cast<double>(kind);
  integrator_.reset();  // the state jumped: multistep history no longer applies
  return true;
}

void Simulation::check_failures() {
  if (failures_.empty()) return;
  const double t = time();
  bool need_eval = false;
  for (const auto& f : failures_) need_eval |= f.trigger != FailureTrigger::AtTime;
  const Evaluation& ev = need_eval ? evaluation_now() : scratch_.scratch;
  const Controls u = need_eval ? controls() : Controls{};
  const OutputContext ctx{*model_, state_, ev, u, t, env_.earth, r_E0_, R_NE0_};
  for (const auto& f : failures_) {
    if (static_cast<int>(f.kind) <= static_cast<int>(engine_failure_of(*model_, state_, f.engine))) continue;  // latched
    bool fire = false;
    switch (f.trigger) {
      case FailureTrigger::AtTime: fire = t + 1e-9 * dt_ >= f.time; break;
      case FailureTrigger::Above: fire = f.channel.value(ctx) > f.value; break;
      case FailureTrigger::Below: fire = f.channel.value(ctx) < f.value; break;
    }
    if (fire) fail_engine(f.engine, f.kind);
  }
}

void Simulation::advance_turbulence() {
  // Once per step (not per integrator stage), with the current airspeed and height above ground;
  // the filters are exact for any step, and the outputs are held over the step in the state.
  const Evaluation& ev = evaluation_now();
  turbulence_->step(turbulence_state_, dt_, ev.air.tas, std::max(ev.geodetic.alt - ground_alt_, 0.0));
  const TurbulenceOutput out = output(turbulence_state_);
  double* slot = state_.d.data() + model_->layout.turbulence;
  slot[0] = out.u_mps; slot[1] = out.v_mps; slot[2] = out.w_mps;
  slot[3] = out.p_radps; slot[4] = out.q_radps; slot[5] = out.r_radps;
}

void Simulation::set_steady_wind(const Vec3& wind_N) {
  WindFieldSpec spec = env_.wind.spec();
  spec.steady_N_mps = wind_N;
  env_.wind = WindField(std::move(spec));
}

void Simulation::set_state(const State& x) {
  if (!x.conforms(model_->layout))
    throw ModelError(model_->source_file, 0, "state",
                     "expected a state of " + std::to_string(model_->layout.continuous) + " continuous and " +
                         std::to_string(model_->layout.discrete) + " discrete values (this aircraft's layout), got " +
                         std::to_string(x.x.size()) + " and " + std::to_string(x.d.size()));
  state_ = x;
  finite_ok_ = true;
  integrator_.reset();
  for (Checkpoint& c : checkpoints_) c.steps = -1;  // earlier states are not this run's any more
  take_checkpoints();
}

SimulationSnapshot Simulation::save() const {
  SimulationSnapshot s;
  s.state = state_;
  s.steps = steps_;
  if (turbulence_) s.turbulence = turbulence_state_;
  return s;
}

void Simulation::restore(const SimulationSnapshot& snap) {
  if (snap.version != SimulationSnapshot::kVersion)
    throw ModelError(model_->source_file, 0, "snapshot",
                     "saved with state layout version " + std::to_string(snap.version) + "; this build reads version " +
                         std::to_string(SimulationSnapshot::kVersion));
  set_state(snap.state);
  steps_ = snap.steps;
  for (Checkpoint& c : checkpoints_) c.steps = -1;
  take_checkpoints();
  if (turbulence_ && snap.turbulence) turbulence_state_ = *snap.turbulence;
  integrator_.reset();
}

void Simulation::reset() {
  state_ = initial_;
  steps_ = 0;
  integrator_.reset();
  ws_.clamped_lookups = 0;
  ws_.evaluations = 0;
  finite_ok_ = true;
  saturated_steps_.fill(0);
  for (Checkpoint& c : checkpoints_) c.steps = -1;
  take_checkpoints();
  if (turbulence_) turbulence_state_ = turbulence_->initial_state(turbulence_stream_);
  check_failures();
}

StepStatus Simulation::step() {
  const double t = time();
  const AircraftModel& model = *model_;
  if (turbulence_) advance_turbulence();
  auto f = [&](const State& x, double tt, State& xdot) {
    derivatives(model, env_, x, inputs_.at(tt, base_controls_), tt, ws_, xdot);
  };
  // Saturation, from the commands at the step's start (counted between steps, not per stage).
  const Controls u0 = inputs_.at(t, base_controls_);
  for (int c = 0; c < kControlCount; ++c)
    if (count_saturation_[static_cast<std::size_t>(c)] && actuator_saturated(model, u0, c)) ++saturated_steps_[static_cast<std::size_t>(c)];
  before_ = state_;  // a copy into the same size: nothing allocated
  integrator_.step(f, state_, t, dt_);
  state_.normalize_attitude();
  if (!model.tanks.empty()) clamp_fuel(model, before_, state_);
  ++steps_;
  if (!state_.all_finite()) {
    finite_ok_ = false;
    return StepStatus::NonFiniteState;
  }
  take_checkpoints();
  // A DAVE-ML control law runs once per step (at the step's start time, so the state logged at
  // that time carries the commands it flies the next step with), held over the step in the state.
  if (model.daveml) daveml_sample_control_law(model, env_, inputs_.at(time(), base_controls_), time(), scratch_, state_);
  check_failures();
  if (stop_alt_ > -1e29) {
    const Geodetic g = env_.earth.geodetic(state_.r_I(), time());
    if (g.alt < stop_alt_) return StepStatus::BelowStopAltitude;
  }
  return StepStatus::Ok;
}

StepStatus Simulation::run(double until_s) {
  const auto target = static_cast<std::int64_t>(std::llround(until_s / dt_));
  while (steps_ < target) {
    const StepStatus st = step();
    if (st != StepStatus::Ok) return st;
  }
  return StepStatus::Ok;
}

Evaluation Simulation::evaluate_now() const { return evaluation_now(); }

const Evaluation& Simulation::evaluation_now() const {
  // A fresh count each time: outputs must not depend on how often they were asked for.
  scratch_.clamped_lookups = 0;
  evaluate(*model_, env_, state_, controls(), time(), scratch_, scratch_.scratch);
  return scratch_.scratch;
}

}  // namespace fdmkit

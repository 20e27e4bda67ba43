#pragma once
// A simulation: one shared immutable model, its own state, time, inputs and integrator.
// Time is kept exact as an integer step count.
#include <cstdint>

#include <optional>

#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/env/turbulence.hpp"
#include "fdmkit/sim/scenario.hpp"

namespace fdmkit {

// The rigid-body state at the scenario's initial condition (the rigid body only: a Simulation
// conforms it to its model's layout).
State initial_state(const EarthModel& earth, const InitialCondition& ic);

enum class StepStatus { Ok, NonFiniteState, BelowStopAltitude };

// Everything needed to continue a run exactly: the state (continuous and discrete), the step count
// and the turbulence filters with their random stream. (Adams-Bashforth history restarts on
// restore.) `layout_version` ties a saved state to the layout it was saved with.
struct SimulationSnapshot {
  static constexpr int kVersion = 2;  // 2: model-owned layout, discrete values apart
  int version = kVersion;
  State state;
  std::int64_t steps = 0;
  std::optional<TurbulenceState> turbulence;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);

  StepStatus step();                 // advance one dt
  StepStatus run(double until_s);    // step until time >= until_s or a stop condition
  void reset();

  double time() const { return static_cast<double>(steps_) * dt_; }
  std::int64_t steps() const { return steps_; }
  double dt() const { return dt_; }
  const State& state() const { return state_; }
  // A state of this model's layout (State(model().layout) or one taken from state()); a state of
  // another size is refused (ModelError): its values would land in the wrong places.
  void set_state(const State& x);
  Controls controls() const { return inputs_.at(time(), base_controls_); }
  void set_base_controls(const Controls& u) { base_controls_ = u; }
  const Controls& base_controls() const { return base_controls_; }
  // Replaces the steady part of the wind (e.g. a command from outside); shear, gusts and
  // turbulence stay.
  void set_steady_wind(const Vec3& wind_N);

  // Latches a failure in engine `engine`'s discrete state now (the UDP control's fail_engine); false
  // when there is no such engine. A milder failure does not replace a more severe one.
  bool fail_engine(int engine, EngineFailure kind);

  SimulationSnapshot save() const;
  void restore(const SimulationSnapshot& snap);
  bool has_turbulence() const { return turbulence_.has_value(); }
  const Workspace& workspace() const { return ws_; }
  const AircraftModel& model() const { return *model_; }
  const Environment& environment() const { return env_; }
  const Integrator& integrator() const { return integrator_; }

  // Everything worth logging at the current time.
  Evaluation evaluate_now() const;
  // The same, evaluated into this simulation's scratch (no allocation): valid until the next call.
  const Evaluation& evaluation_now() const;

 private:
  AircraftModelPtr model_;
  Environment env_;
  InputSchedule inputs_;
  Controls base_controls_;
  State initial_;
  State state_;
  Integrator integrator_;
  Workspace ws_;
  mutable Workspace scratch_;  // evaluations between steps (outputs, turbulence, triggers)
  State before_;               // the state before the current step (fuel clamp)
  double dt_;
  double stop_alt_;
  double ground_alt_;
  std::int64_t steps_ = 0;
  std::optional<TurbulenceModel> turbulence_;
  std::uint64_t turbulence_stream_ = 0;
  TurbulenceState turbulence_state_{};
  void advance_turbulence();
  // [[failure]] triggers, checked at the start and after every step.
  std::vector<EngineFailureSpec> failures_;
  Vec3 r_E0_ = Vec3::Zero();
  Mat3 R_NE0_ = Mat3::Identity();
  void check_failures();
};

}  // namespace fdmkit

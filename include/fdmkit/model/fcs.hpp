#pragma once
// A flight-control system as data (JSBSim's <system>, <autopilot>, <flight_control>): components
// run in order once per frame over one signal array. Built by a reader (io/fcs_toml.hpp for
// fdmkit's TOML, the JSBSim reader for <channel>s), run by dynamics/fcs_run.hpp. docs/fcs.md lists
// every kind with its JSBSim meaning.
//
// The signal array `s` has one slot per named value: properties, component outputs, constants and
// parameters. Every parameter JSBSim allows to be "a number or a property" (a gain, clip limits, a
// switch value, pid gains, filter coefficients...) is a slot index, and a number gets a slot whose
// default holds it: a component never tells constants from properties. Memory (filter histories,
// integrators, delay buffers) lives in a separate `states` array (the model's discrete state).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fdmkit/model/dave_program.hpp"

namespace fdmkit {

enum class FcsKind : std::uint8_t {
  Gain,              // pure_gain:          out = gain * in
  ScheduledGain,     // scheduled_gain:     out = gain * table(...) * in
  AerosurfaceScale,  // aerosurface_scale:  domain -> range (zero centred or not), times gain
  Summer,            // summer:             sum of inputs + bias
  Switch,            // switch:             first passing test's value, else the default
  Pid,               // pid
  Integrator,        // integrator:         a pid with ki = c1 (JSBSim: <pid> with trap by default)
  Lag,               // lag_filter:         c1 / (s + c1)
  LeadLag,           // lead_lag_filter:    (c1 s + c2) / (c3 s + c4)
  Washout,           // washout_filter:     s / (s + c1)
  SecondOrder,       // second_order_filter:(c1 s^2 + c2 s + c3) / (c4 s^2 + c5 s + c6)
  Kinematic,         // kinematic:          traverses detents at given times
  Deadband,          // deadband
  Function,          // fcs_function:       a tape range of `FcsSystem::functions` (times the input)
  Actuator,          // actuator
  Sensor,            // sensor
  Angle,             // angle:              signed shortest difference target - source
  Distributor,       // distributor:        cases assigning values to signals
  WaypointHeading,   // waypoint_heading
  WaypointDistance,  // waypoint_distance
  Accelerometer,     // accelerometer (a sensor of the specific force at a point)
  Gyro,              // gyro (a sensor of the body rates along an axis)
  Magnetometer,      // magnetometer (a sensor of the Earth's field along an axis)
  LinearActuator,    // linear_actuator
};

// One input; JSBSim writes `-fcs/x` to negate it.
struct FcsInput {
  int slot = -1;
  bool negate = false;
};

// A node of a condition tree (JSBSim's FGCondition): a leaf compares two slots, a group combines
// its children (indices into the same vector) with AND or OR.
enum class FcsCompare : std::uint8_t { Eq, Ne, Gt, Ge, Lt, Le };
struct FcsCondition {
  bool group = false;
  bool logic_or = false;      // group: OR (else AND, JSBSim's default)
  std::vector<int> children;  // group: conditions[children[k]]
  int a = -1;                 // leaf: s[a] cmp s[b]
  FcsCompare cmp = FcsCompare::Eq;
  int b = -1;
};

struct FcsSwitchTest {
  int condition = -1;  // root in FcsComponent::conditions
  FcsInput value;      // a number (a constant slot) or a (possibly negated) property
};

struct FcsAssignment {
  int target = -1;  // the signal written
  FcsInput value;
};
struct FcsCase {
  int condition = -1;  // -1: always
  std::vector<FcsAssignment> assignments;
};

enum class FcsIntegration : std::uint8_t { None, Rect, Trap, AB2, AB3 };
enum class FcsNoise : std::uint8_t { None, Percent, Absolute };

struct FcsComponent {
  FcsKind kind = FcsKind::Gain;
  std::string name;              // load time only (errors, listings)
  std::vector<FcsInput> inputs;  // summer: all; others: the first (fcs_function: optional)
  int output = -1;               // the component's own signal (JSBSim: fcs/<name>); -1 for a distributor
  std::vector<int> extra_outputs;  // <output> elements: copies of the output
  int clip_min = -1, clip_max = -1;  // <clipto>: both or neither
  bool clip_cyclic = false;
  int delay_frames = 0;          // <delay> (a seconds delay is converted to frames at load)

  // Gain, ScheduledGain, AerosurfaceScale: gain (slot; -1 = 1). Deadband: gain (number).
  int gain = -1;
  double gain_value = 1.0;       // Deadband's plain-number gain; Sensor's gain (0 = none)
  DaveProgram::TableFn table;    // ScheduledGain: the schedule (its dims read slots of s)
  double domain_min = -1.0, domain_max = 1.0, range_min = 0.0, range_max = 0.0;  // AerosurfaceScale
  bool zero_centered = true;
  double bias = 0.0;             // Summer, Actuator, Sensor

  // Switch
  std::vector<FcsCondition> conditions;
  std::vector<FcsSwitchTest> tests;  // in order; the first passing wins
  FcsInput default_value;            // slot -1: 0

  // Distributor
  std::vector<FcsCase> cases;
  bool exclusive = false;

  // Pid, Integrator (ki = c1)
  int kp = -1, ki = -1, kd = -1;   // -1 = 0
  FcsIntegration integration = FcsIntegration::AB2;  // JSBSim's default for <ki>; Integrator: Trap
  int trigger = -1;                // |s| >= 1e-6 holds the integrator, s < 0 resets it
  int pvdot = -1;                  // derivative of the process variable (else a difference)
  bool pid_standard = false;       // kp (in + I + kd d) instead of kp in + I + kd d

  // Filters: c1..c6 as slots (c[0] is c1); -1 = 0.
  std::array<int, 6> c{-1, -1, -1, -1, -1, -1};

  // Kinematic
  std::vector<double> detents, transition_times_s;
  bool kinematic_scale = true;     // input scaled by the last detent (JSBSim's default; <noscale/> off)

  // Deadband (width slot), Actuator (plain numbers)
  int width = -1;
  double deadband_width = 0.0, hysteresis_width = 0.0;
  // Actuator: lag (slot, 1/s), rate limits (slots, per s), failure flags and the saturated flag.
  int lag = -1;
  int rate_limit_incr = -1, rate_limit_decr = -1;
  int fail_zero = -1, fail_hardover = -1, fail_stuck = -1;
  int saturated_output = -1;

  // Sensor (also Accelerometer, Gyro, Magnetometer)
  double sensor_lag = 0.0;       // 1/s, 0 = none
  double noise = 0.0;
  FcsNoise noise_type = FcsNoise::None;
  bool noise_gaussian = false;   // else uniform in [-1, 1]
  double drift_rate = 0.0;
  int bits = 0;                  // quantisation: 2^bits divisions of [quant_min, quant_max]
  double quant_min = 0.0, quant_max = 0.0;
  int quantized_output = -1;     // the integer count (JSBSim's quantization name), or -1
  int fail_low = -1, fail_high = -1;  // Sensor: fail_stuck above too

  // Angle: target and source angles; WaypointHeading/Distance: target and source lat, lon.
  int target = -1, source = -1;
  int target_lat = -1, target_lon = -1, source_lat = -1, source_lon = -1;
  double target_unit = 1.0, source_unit = 1.0;  // to radians (1 or pi/180), per input
  double target_lon_unit = 1.0, source_lon_unit = 1.0;
  double output_unit = 1.0;      // rad -> output (1 or 180/pi); WaypointDistance: m -> output
  bool spherical = false;        // waypoints: on a sphere of radius sphere_radius_m (else WGS-84)
  double sphere_radius_m = 6371008.8;

  // Accelerometer: specific force at the CG (body, m/s^2), body rates, angular acceleration, the
  // sensor's position from the CG (body, m) and its axis (unit, body). Gyro: body rates and axis.
  // Magnetometer: the field in body axes (any unit) and axis. Each triple is three slots.
  std::array<int, 3> specific_force{-1, -1, -1}, rates{-1, -1, -1}, angular_accel{-1, -1, -1};
  std::array<int, 3> field{-1, -1, -1};
  std::array<double, 3> location_m{0.0, 0.0, 0.0}, axis{1.0, 0.0, 0.0};

  // LinearActuator
  int set = -1, reset = -1, versus = -1;  // -1: set = 1, reset = 0, versus = 0
  int linear_bias = -1;
  double module = 1.0, linear_hysteresis = 0.1, linear_rate = 0.3, linear_lag = 0.0, linear_gain = 1.0;  // JSBSim's defaults

  // Function: tape instructions [tape_begin, tape_end) of FcsSystem::functions compute s[result].
  int tape_begin = 0, tape_end = 0, result = -1;

  // Memory: states [state, state + state_count) of the FCS's discrete states (fcs_assign_states).
  int state = -1;
  int state_count = 0;

  // Precomputed by fcs_prepare (never in the step): discrete coefficients at `prepared_dt`.
  std::array<double, 5> coef{};
  bool coef_dynamic = false;   // a coefficient comes from a non-constant slot: recomputed per frame
  double prepared_dt = 0.0;    // the frame time of `coef` (dt times its channel's rate)
};

// A JSBSim <channel>: components [first, first + count) run every exec_rate frames (with a
// frame time of exec_rate * dt), and only while s[enable] is non-zero (enable -1: always).
struct FcsChannel {
  std::string name;
  int first = 0, count = 0;
  int exec_rate = 1;
  int enable = -1;
  int counter_state = -1;  // its frame counter, in the FCS's states
};

struct FcsSystem {
  std::vector<double> signal_defaults;  // initial value of every slot
  std::vector<std::string> signal_names;  // load time: for errors and output
  std::vector<bool> signal_constant;    // true: never written (numbers): coefficients precomputed
  std::vector<FcsComponent> components;  // run in this order, as JSBSim does
  std::vector<FcsChannel> channels;     // empty: one channel of every component, every frame
  int state_count = 0;
  std::vector<double> state_defaults;
  // Optional: a compiled tape over the SAME signal array; a Function component runs a range of it.
  const DaveProgram* functions = nullptr;
  std::uint64_t seed = 0;               // sensor noise: splitmix64 of (seed, step, component)
  double prepared_dt = 0.0;             // the simulation dt fcs_prepare was called with

  int signal_count() const { return static_cast<int>(signal_defaults.size()); }
};

// Load time: gives every component its memory (state, state_count) and the channels their frame
// counters, sets state_count and state_defaults. Readers call it once the components are complete.
void fcs_assign_states(FcsSystem& fcs);

// The number of states a component of this kind keeps (its filter history, delay ring...).
int fcs_state_count(const FcsComponent& c);

}  // namespace fdmkit

// One frame of a flight-control system, component by component, with JSBSim's semantics
// (src/models/flight_control/FG*.cpp of JSBSim; docs/fcs.md): the order of the operations inside
// each component, its first-frame behaviour and its clipping follow JSBSim's.
#include "fdmkit/dynamics/fcs_run.hpp"

#include <algorithm>
#include <cmath>

#include "fdmkit/env/geodesic_inverse.hpp"

namespace fdmkit {
namespace {

inline double val(const double* s, int slot, double otherwise) { return slot >= 0 ? s[slot] : otherwise; }
inline double in(const double* s, const FcsInput& i) {
  if (i.slot < 0) return 0.0;
  return i.negate ? -s[i.slot] : s[i.slot];
}
inline double first_input(const double* s, const FcsComponent& c) { return c.inputs.empty() ? 0.0 : in(s, c.inputs[0]); }
inline bool flag(const double* s, int slot) { return slot >= 0 && s[slot] != 0.0; }

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

bool is_filter(FcsKind k) {
  return k == FcsKind::Lag || k == FcsKind::LeadLag || k == FcsKind::Washout || k == FcsKind::SecondOrder;
}

// Lag coefficients of c1/(s + c1) (the actuator's and the sensor's lag too).
inline void lag_coefficients(double c1, double dt, double& ca, double& cb) {
  const double denom = 2.0 + dt * c1;
  ca = dt * c1 / denom;
  cb = (2.0 - dt * c1) / denom;
}

bool evaluate(const FcsComponent& c, int index, const double* s) {
  const FcsCondition& k = c.conditions[static_cast<std::size_t>(index)];
  if (k.group) {
    if (k.logic_or) {
      for (int ch : k.children)
        if (evaluate(c, ch, s)) return true;
      return false;
    }
    for (int ch : k.children)
      if (!evaluate(c, ch, s)) return false;
    return true;
  }
  const double a = s[k.a], b = s[k.b];
  switch (k.cmp) {
    case FcsCompare::Eq: return a == b;
    case FcsCompare::Ne: return a != b;
    case FcsCompare::Gt: return a > b;
    case FcsCompare::Ge: return a >= b;
    case FcsCompare::Lt: return a < b;
    case FcsCompare::Le: return a <= b;
  }
  return false;
}

// <delay>: the value written delay_frames frames ago (a ring buffer and its index at the end).
double delay(const FcsComponent& c, double* st, double output, bool trimming) {
  const int n = c.delay_frames;
  double* ring = st + c.state_count - (n + 1);
  double& index = ring[n];
  if (trimming) {  // FGFCSComponent::Delay: the whole history takes the value, no latency
    std::fill(ring, ring + n, output);
    return output;
  }
  auto i = static_cast<int>(index);
  ring[i] = output;
  i = (i == n - 1) ? 0 : i + 1;
  index = i;
  return ring[i];
}

double clip(const FcsComponent& c, const double* s, double out) {
  if (c.clip_min < 0 || c.clip_max < 0) return out;
  const double lo = s[c.clip_min], hi = s[c.clip_max];
  const double range = hi - lo;
  if (range < 0.0) return out;  // JSBSim ignores a clip whose max is below its min
  if (c.clip_cyclic && range != 0.0) {
    double v = std::fmod(out - lo, range) + lo;
    if (v < lo) v += range;
    return v;
  }
  return std::clamp(out, lo, hi);
}

void set_output(const FcsComponent& c, double* s, double out) {
  if (c.output >= 0) s[c.output] = out;
  for (int o : c.extra_outputs) s[o] = out;
}

// A filter's steady output for a constant input: its gain at s = 0 (JSBSim's trim runs frame
// after frame until the state settles, which is this limit). NaN when it has none (a pole at 0).
double filter_dc_gain(const FcsComponent& c, const double* s) {
  auto C = [&](int i) { return val(s, c.c[static_cast<std::size_t>(i)], 0.0); };
  switch (c.kind) {
    case FcsKind::Lag: return 1.0;
    case FcsKind::Washout: return 0.0;
    case FcsKind::LeadLag: return C(3) != 0.0 ? C(1) / C(3) : NAN;
    case FcsKind::SecondOrder: return C(5) != 0.0 ? C(2) / C(5) : NAN;
    default: return NAN;
  }
}

double filter(const FcsComponent& c, const FcsSystem& fcs, const double* s, double* st, double dt, bool trimming) {
  // st: [0] initialised, [1] in(k-1), [2] in(k-2), [3] out(k-1), [4] out(k-2).
  double out;
  double input = first_input(s, c);
  const double dc = trimming ? filter_dc_gain(c, s) : NAN;
  if (trimming && std::isfinite(dc)) {
    // Settled: the history is the constant input and its steady output, so the run continues
    // from the trim without a transient.
    out = dc * input;
    st[0] = 1.0;
    st[1] = st[2] = input;
    st[3] = st[4] = out;
    return out;
  }
  if (st[0] == 0.0) {
    // JSBSim's first frame: the output and the history take the filter's input member, zero
    // after a reset (FGFilter::Run with Initialize set).
    input = 0.0;
    out = 0.0;
    st[0] = 1.0;
    st[1] = st[2] = st[3] = st[4] = 0.0;
  } else {
    std::array<double, 5> k = c.coef;
    if (c.coef_dynamic || dt != c.prepared_dt) {
      std::array<double, 6> cv{};
      for (int i = 0; i < 6; ++i) cv[static_cast<std::size_t>(i)] = val(s, c.c[static_cast<std::size_t>(i)], 0.0);
      k = fcs_filter_coefficients(c.kind, cv.data(), dt);
    }
    switch (c.kind) {
      case FcsKind::Lag: out = (input + st[1]) * k[0] + st[3] * k[1]; break;
      case FcsKind::LeadLag: out = input * k[0] + st[1] * k[1] + st[3] * k[2]; break;
      case FcsKind::SecondOrder: out = input * k[0] + st[1] * k[1] + st[2] * k[2] - st[3] * k[3] - st[4] * k[4]; break;
      case FcsKind::Washout: out = (input - st[1]) * k[0] + st[3] * k[1]; break;
      default: out = 0.0; break;
    }
  }
  st[4] = st[3];
  st[3] = out;
  st[2] = st[1];
  st[1] = input;
  return out;
}

double pid(const FcsComponent& c, const double* s, double* st, double dt, bool trimming) {
  // st: [0] integral, [1] input one frame back, [2] two frames back.
  const double input = first_input(s, c);
  if (trimming) {
    // fdmkit holds the integral during a trim (JSBSim keeps integrating over the trim's frames);
    // the input history is the current input, so no derivative kick follows the trim.
    const double kp = val(s, c.kp, 0.0), kd = val(s, c.kd, 0.0);
    const double dval = c.pvdot >= 0 ? s[c.pvdot] : 0.0;
    st[1] = st[2] = input;
    return c.pid_standard ? kp * (input + st[0] + kd * dval) : kp * input + st[0] + kd * dval;
  }
  const double dval = c.pvdot >= 0 ? s[c.pvdot] : (input - st[1]) / dt;
  const double test = val(s, c.trigger, 0.0);
  double delta = 0.0;
  if (std::abs(test) < 0.000001) {
    switch (c.integration) {
      case FcsIntegration::Rect: delta = input; break;
      case FcsIntegration::Trap: delta = 0.5 * (input + st[1]); break;
      case FcsIntegration::AB2: delta = 1.5 * input - 0.5 * st[1]; break;
      case FcsIntegration::AB3: delta = (23.0 * input - 16.0 * st[1] + 5.0 * st[2]) / 12.0; break;
      case FcsIntegration::None: delta = 0.0; break;
    }
  }
  if (test < 0.0) st[0] = 0.0;  // a negative trigger resets the integrator
  st[0] += val(s, c.ki, 0.0) * dt * delta;
  const double kp = val(s, c.kp, 0.0), kd = val(s, c.kd, 0.0);
  const double out = c.pid_standard ? kp * (input + st[0] + kd * dval) : kp * input + st[0] + kd * dval;
  st[2] = test < 0.0 ? 0.0 : st[1];
  st[1] = input;
  return out;
}

double actuator(const FcsComponent& c, const FcsSystem& fcs, double* s, double* st, double dt, bool trimming) {
  // st: [0] initialised, [1] previous output, [2] lag input, [3] lag output, [4] rate-limited
  // output, [5] hysteresis output (FGActuator::Run).
  double input = first_input(s, c);
  if (flag(s, c.fail_zero)) input = 0.0;
  if (flag(s, c.fail_hardover)) input = input < 0.0 ? val(s, c.clip_min, 0.0) : val(s, c.clip_max, 0.0);
  double out = input;
  // In a trim JSBSim's actuator starts over every frame (initialized = 0): lag, rate limit and
  // hysteresis pass their input through.
  const bool initialized = st[0] != 0.0 && !trimming;
  if (flag(s, c.fail_stuck)) {
    out = st[1];
  } else {
    if (c.lag >= 0) {
      const double x = out;
      if (initialized) {
        double ca = c.coef[0], cb = c.coef[1];
        if (c.coef_dynamic || dt != c.prepared_dt) lag_coefficients(s[c.lag], dt, ca, cb);
        out = ca * (x + st[2]) + st[3] * cb;
      }
      st[2] = x;
      st[3] = out;
    }
    if (c.rate_limit_incr >= 0 || c.rate_limit_decr >= 0) {
      const double x = out;
      if (initialized) {
        const double d = x - st[4];
        if (c.rate_limit_incr >= 0) {
          const double r = s[c.rate_limit_incr];
          if (d > dt * r) out = st[4] + r * dt;
        }
        if (c.rate_limit_decr >= 0) {
          const double r = -s[c.rate_limit_decr];
          if (d < dt * r) out = st[4] + r * dt;
        }
      }
      st[4] = out;
    }
    if (c.deadband_width != 0.0) {
      const double h = c.deadband_width / 2.0;
      out = out < -h ? out + h : out > h ? out - h : 0.0;
    }
    if (c.hysteresis_width != 0.0) {
      const double x = out;
      if (initialized) {
        if (x > st[5]) out = std::max(st[5], x - 0.5 * c.hysteresis_width);
        else if (x < st[5]) out = std::min(st[5], x + 0.5 * c.hysteresis_width);
        else out = st[5];
      }
      st[5] = out;
    }
    out += c.bias;
    if (c.delay_frames > 0) out = delay(c, st, out, trimming);
  }
  st[1] = out;
  st[0] = 1.0;
  out = clip(c, s, out);
  if (c.saturated_output >= 0) {
    bool sat = false;
    if (c.clip_min >= 0 && c.clip_max >= 0) {
      const double hi = s[c.clip_max], lo = s[c.clip_min];
      sat = (out >= hi && hi != 0.0) || (out <= lo && lo != 0.0);
    }
    s[c.saturated_output] = sat ? 1.0 : 0.0;
  }
  return out;
}

// The sensor chain of FGSensor::ProcessSensorSignal, after the kind-specific input.
double sensor(const FcsComponent& c, const FcsSystem& fcs, double* s, double* st, double dt, double input,
              std::uint64_t step, int index, bool trimming) {
  // st: [0] lag input back, [1] lag output back, [2] drift.
  if (flag(s, c.fail_stuck)) return c.output >= 0 ? s[c.output] : 0.0;
  double out = input;
  if (c.sensor_lag != 0.0) {
    double ca = c.coef[0], cb = c.coef[1];
    if (dt != c.prepared_dt) lag_coefficients(c.sensor_lag, dt, ca, cb);
    if (!trimming) out = ca * (out + st[0]) + st[1] * cb;  // settled in a trim: the input
    st[1] = out;
    st[0] = input;
  }
  if (c.noise != 0.0 && c.noise_type != FcsNoise::None) {
    const auto k = static_cast<std::uint64_t>(index);
    const double r = c.noise_gaussian ? fcs_gaussian(fcs.seed, step, k) : fcs_uniform(fcs.seed, step, k, 0);
    if (c.noise_type == FcsNoise::Percent) out *= 1.0 + c.noise * r;
    else out += c.noise * r;
  }
  if (c.drift_rate != 0.0) {
    if (!trimming) st[2] += c.drift_rate * dt;
    out += st[2];
  }
  if (c.gain_value != 0.0) out *= c.gain_value;
  out += c.bias;
  if (c.delay_frames > 0) out = delay(c, st, out, trimming);
  if (flag(s, c.fail_low)) out = -HUGE_VAL;
  if (flag(s, c.fail_high)) out = HUGE_VAL;
  if (c.bits != 0) {
    const double granularity = (c.quant_max - c.quant_min) / static_cast<double>(std::int64_t{1} << c.bits);
    out = std::clamp(out, c.quant_min, c.quant_max);
    const double n = std::trunc((out - c.quant_min) / granularity);
    if (c.quantized_output >= 0) s[c.quantized_output] = n;
    out = n * granularity + c.quant_min;
  }
  return clip(c, s, out);
}

double kinematic(const FcsComponent& c, const double* s, double dt, bool trimming) {
  // FGKinemat::Run: the output moves through the detents, each segment at its own rate, for dt.
  const auto& det = c.detents;
  const auto& times = c.transition_times_s;
  double input = first_input(s, c);
  if (c.kinematic_scale) input *= det.back();
  // FGKinemat starts from its first <output> property's value (gear/gear-pos-norm starts down).
  double out = !c.extra_outputs.empty() ? s[c.extra_outputs.front()] : c.output >= 0 ? s[c.output] : 0.0;
  input = std::clamp(input, det.front(), det.back());
  if (trimming) return input;  // FGKinemat: in a trim the output is reached in one frame
  double left = dt;
  const std::size_t n = det.size();
  while (left > 0.0 && std::abs(input - out) > 1e-12 * std::max(1.0, std::abs(input))) {
    std::size_t i = 1;
    while (i < n - 1 && ((input < out) ? det[i] < out : det[i] <= out)) ++i;
    if (times[i] <= 0.0) {
      out = input;
      break;
    }
    const double rate = (det[i] - det[i - 1]) / times[i];
    const double target = std::clamp(input, det[i - 1], det[i]);
    const double need = std::abs((target - out) / rate);
    if (left < need) {
      out += (out < input ? 1.0 : -1.0) * left * rate;
      left = 0.0;
    } else {
      out = target;
      left -= need;
    }
  }
  return out;
}

double linear_actuator(const FcsComponent& c, const double* s, double* st) {
  // FGLinearActuator::Run. st: [0] remembered input, [1] spins, [2] direction, [3] input offset,
  // [4] lag input, [5] lag output.
  const bool set = c.set < 0 || s[c.set] >= 0.5;
  const bool reset = c.reset >= 0 && s[c.reset] >= 0.5;
  double out;
  if (reset) {
    st[0] = st[1] = st[2] = st[3] = 0.0;
    out = 0.0;
  } else {
    if (set) {
      const double input = first_input(s, c) - st[3];
      const double delta = input - st[0];
      if (std::abs(delta) >= c.linear_hysteresis) {
        double versus = 0.0;
        if (c.versus >= 0) {
          const double v = s[c.versus];
          versus = v >= 0.5 ? 1.0 : v <= -0.5 ? -1.0 : 0.0;
        }
        if (std::abs(delta) <= c.module * c.linear_rate) {
          if (delta > 0.0) st[2] = 1.0;
          else if (delta < 0.0) st[2] = -1.0;
        }
        if (versus == 0.0 || versus == st[2]) {
          st[0] = input;
          if (std::abs(delta) >= c.module * c.linear_rate) st[1] += delta < 0.0 ? 1.0 : -1.0;
        } else if (st[2] != 0.0) {
          st[3] += delta;
        }
      }
    }
    out = c.linear_gain * (val(s, c.linear_bias, 0.0) + st[0] + c.module * st[1]);
  }
  if (c.linear_lag > 0.0) {
    const double x = out;
    out = c.coef[0] * (x + st[4]) + st[5] * c.coef[1];
    st[4] = x;
    st[5] = out;
  }
  return out;
}

inline double dot3(const std::array<double, 3>& a, double x, double y, double z) { return a[0] * x + a[1] * y + a[2] * z; }

double accelerometer_input(const FcsComponent& c, const double* s) {
  // a = f + alpha x r + w x (w x r) at the sensor, along its axis (FGAccelerometer::Run).
  const double fx = val(s, c.specific_force[0], 0.0), fy = val(s, c.specific_force[1], 0.0), fz = val(s, c.specific_force[2], 0.0);
  const double p = val(s, c.rates[0], 0.0), q = val(s, c.rates[1], 0.0), r = val(s, c.rates[2], 0.0);
  const double ax = val(s, c.angular_accel[0], 0.0), ay = val(s, c.angular_accel[1], 0.0), az = val(s, c.angular_accel[2], 0.0);
  const double rx = c.location_m[0], ry = c.location_m[1], rz = c.location_m[2];
  const double tx = ay * rz - az * ry, ty = az * rx - ax * rz, tz = ax * ry - ay * rx;
  const double wx = q * rz - r * ry, wy = r * rx - p * rz, wz = p * ry - q * rx;
  const double cx = q * wz - r * wy, cy = r * wx - p * wz, cz = p * wy - q * wx;
  return dot3(c.axis, fx + tx + cx, fy + ty + cy, fz + tz + cz);
}

double run_component(const FcsSystem& fcs, const FcsComponent& c, int index, double* s, double* states,
                     double dt, std::uint64_t step, bool trimming) {
  double* st = c.state >= 0 ? states + c.state : nullptr;
  double out = 0.0;
  switch (c.kind) {
    case FcsKind::Gain: out = val(s, c.gain, 1.0) * first_input(s, c); break;
    case FcsKind::ScheduledGain: {
      bool clamped = false;
      out = val(s, c.gain, 1.0) * DaveProgram::table_lookup(c.table, s, clamped) * first_input(s, c);
      break;
    }
    case FcsKind::AerosurfaceScale: {
      const double x = first_input(s, c);
      if (c.zero_centered) out = x == 0.0 ? 0.0 : x > 0.0 ? x / c.domain_max * c.range_max : x / c.domain_min * c.range_min;
      else out = c.range_min + (x - c.domain_min) / (c.domain_max - c.domain_min) * (c.range_max - c.range_min);
      out *= val(s, c.gain, 1.0);
      break;
    }
    case FcsKind::Summer:
      for (const FcsInput& i : c.inputs) out += in(s, i);
      out += c.bias;
      break;
    case FcsKind::Switch: {
      bool pass = false;
      for (const FcsSwitchTest& t : c.tests)
        if (t.condition < 0 || evaluate(c, t.condition, s)) {
          out = in(s, t.value);
          pass = true;
          break;
        }
      if (!pass) out = in(s, c.default_value);
      if (c.delay_frames > 0) out = delay(c, st, out, trimming);
      break;
    }
    case FcsKind::Pid:
    case FcsKind::Integrator: out = pid(c, s, st, dt, trimming); break;
    case FcsKind::Lag:
    case FcsKind::LeadLag:
    case FcsKind::Washout:
    case FcsKind::SecondOrder: out = filter(c, fcs, s, st, dt, trimming); break;
    case FcsKind::Kinematic: out = kinematic(c, s, dt, trimming); break;
    case FcsKind::Deadband: {
      const double x = first_input(s, c), h = 0.5 * val(s, c.width, 0.0);
      out = x < -h ? (x + h) * c.gain_value : x > h ? (x - h) * c.gain_value : 0.0;
      break;
    }
    case FcsKind::Function:
      if (fcs.functions) fcs.functions->evaluate_range(s, c.tape_begin, c.tape_end);
      out = c.result >= 0 ? s[c.result] : 0.0;
      if (!c.inputs.empty()) out *= first_input(s, c);
      break;
    case FcsKind::Actuator:
      set_output(c, s, actuator(c, fcs, s, st, dt, trimming));  // clipped inside (its saturation flag)
      return 0.0;
    case FcsKind::Sensor:
      set_output(c, s, sensor(c, fcs, s, st, dt, first_input(s, c), step, index, trimming));
      return 0.0;
    case FcsKind::Accelerometer:
      set_output(c, s, sensor(c, fcs, s, st, dt, accelerometer_input(c, s), step, index, trimming));
      return 0.0;
    case FcsKind::Gyro:
      set_output(c, s, sensor(c, fcs, s, st, dt,
                              dot3(c.axis, val(s, c.rates[0], 0.0), val(s, c.rates[1], 0.0), val(s, c.rates[2], 0.0)),
                              step, index, trimming));
      return 0.0;
    case FcsKind::Magnetometer:
      set_output(c, s, sensor(c, fcs, s, st, dt,
                              dot3(c.axis, val(s, c.field[0], 0.0), val(s, c.field[1], 0.0), val(s, c.field[2], 0.0)),
                              step, index, trimming));
      return 0.0;
    case FcsKind::Angle: {
      // The signed shortest angle from source to target (FGAngles::Run: acos of the dot product,
      // signed by the cross product).
      const double a1 = s[c.source] * c.source_unit, a2 = s[c.target] * c.target_unit;
      const double x1 = std::cos(a1), y1 = std::sin(a1), x2 = std::cos(a2), y2 = std::sin(a2);
      const double d = std::acos(std::clamp(x1 * x2 + y1 * y2, -1.0, 1.0));
      out = (x1 * y2 >= x2 * y1 ? d : -d) * c.output_unit;
      break;
    }
    case FcsKind::Distributor: {
      bool done = false;
      for (const FcsCase& k : c.cases) {
        if (k.condition >= 0) {
          if (!evaluate(c, k.condition, s) || (c.exclusive && done)) continue;
          done = true;
        }
        for (const FcsAssignment& a : k.assignments) s[a.target] = in(s, a.value);
      }
      return 0.0;  // no output of its own
    }
    case FcsKind::WaypointHeading:
    case FcsKind::WaypointDistance: {
      const Ellipsoid e = c.spherical ? Ellipsoid{c.sphere_radius_m, 0.0} : kWgs84;
      const GeodesicInverse g = geodesic_inverse(s[c.source_lat] * c.source_unit, s[c.source_lon] * c.source_lon_unit,
                                                 s[c.target_lat] * c.target_unit, s[c.target_lon] * c.target_lon_unit, e);
      out = (c.kind == FcsKind::WaypointHeading ? g.azimuth_rad : g.distance_m) * c.output_unit;
      break;
    }
    case FcsKind::LinearActuator:
      set_output(c, s, linear_actuator(c, s, st));  // JSBSim does not clip it
      return 0.0;
  }
  set_output(c, s, clip(c, s, out));
  return 0.0;
}

}  // namespace

std::array<double, 5> fcs_filter_coefficients(FcsKind kind, const double* C, double dt) {
  // C[0] is c1. FGFilter::CalculateDynamicFilters.
  std::array<double, 5> k{};
  switch (kind) {
    case FcsKind::Lag: lag_coefficients(C[0], dt, k[0], k[1]); break;
    case FcsKind::LeadLag: {
      const double d = 2.0 * C[2] + dt * C[3];
      k[0] = (2.0 * C[0] + dt * C[1]) / d;
      k[1] = (dt * C[1] - 2.0 * C[0]) / d;
      k[2] = (2.0 * C[2] - dt * C[3]) / d;
      break;
    }
    case FcsKind::SecondOrder: {
      const double d = 4.0 * C[3] + 2.0 * C[4] * dt + C[5] * dt * dt;
      k[0] = (4.0 * C[0] + 2.0 * C[1] * dt + C[2] * dt * dt) / d;
      k[1] = (2.0 * C[2] * dt * dt - 8.0 * C[0]) / d;
      k[2] = (4.0 * C[0] - 2.0 * C[1] * dt + C[2] * dt * dt) / d;
      k[3] = (2.0 * C[5] * dt * dt - 8.0 * C[3]) / d;
      k[4] = (4.0 * C[3] - 2.0 * C[4] * dt + C[5] * dt * dt) / d;
      break;
    }
    case FcsKind::Washout: {
      const double d = 2.0 + dt * C[0];
      k[0] = 2.0 / d;
      k[1] = (2.0 - dt * C[0]) / d;
      break;
    }
    default: break;
  }
  return k;
}

double fcs_uniform(std::uint64_t seed, std::uint64_t step, std::uint64_t component, std::uint64_t draw) {
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(splitmix64(seed) ^ step) ^ component) ^ draw);
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;  // 53 bits in [0, 2), shifted
}

double fcs_gaussian(std::uint64_t seed, std::uint64_t step, std::uint64_t component) {
  // Box-Muller from two uniforms in (0, 1].
  const double u1 = 0.5 * (1.0 - fcs_uniform(seed, step, component, 1));
  const double u2 = 0.5 * (1.0 + fcs_uniform(seed, step, component, 2));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

void fcs_prepare(FcsSystem& fcs, double dt) {
  auto constant = [&](int slot) {
    return slot < 0 || (static_cast<std::size_t>(slot) < fcs.signal_constant.size() && fcs.signal_constant[static_cast<std::size_t>(slot)]);
  };
  auto value = [&](int slot) { return slot < 0 ? 0.0 : fcs.signal_defaults[static_cast<std::size_t>(slot)]; };
  // A channel run every n frames sees n dt; its components are prepared for that.
  std::vector<double> comp_dt(fcs.components.size(), dt);
  for (const FcsChannel& ch : fcs.channels)
    for (int k = ch.first; k < ch.first + ch.count; ++k) comp_dt[static_cast<std::size_t>(k)] = dt * std::max(1, ch.exec_rate);
  for (std::size_t i = 0; i < fcs.components.size(); ++i) {
    FcsComponent& c = fcs.components[i];
    const double h = comp_dt[i];
    c.prepared_dt = h;
    c.coef_dynamic = false;
    if (is_filter(c.kind)) {
      std::array<double, 6> cv{};
      for (std::size_t j = 0; j < 6; ++j) {
        cv[j] = value(c.c[j]);
        c.coef_dynamic |= !constant(c.c[j]);
      }
      c.coef = fcs_filter_coefficients(c.kind, cv.data(), h);
    } else if (c.kind == FcsKind::Actuator && c.lag >= 0) {
      lag_coefficients(value(c.lag), h, c.coef[0], c.coef[1]);
      c.coef_dynamic = !constant(c.lag);
    } else if (c.sensor_lag != 0.0) {
      lag_coefficients(c.sensor_lag, h, c.coef[0], c.coef[1]);
    } else if (c.kind == FcsKind::LinearActuator && c.linear_lag > 0.0) {
      lag_coefficients(c.linear_lag, h, c.coef[0], c.coef[1]);
    }
  }
  fcs.prepared_dt = dt;
}

void fcs_reset(const FcsSystem& fcs, double* s, double* states) {
  std::copy(fcs.signal_defaults.begin(), fcs.signal_defaults.end(), s);
  std::copy(fcs.state_defaults.begin(), fcs.state_defaults.end(), states);
}

void fcs_run(const FcsSystem& fcs, double* s, double* states, double dt, std::uint64_t step_index, bool trimming) {
  const int n = static_cast<int>(fcs.components.size());
  if (fcs.channels.empty()) {
    for (int i = 0; i < n; ++i) run_component(fcs, fcs.components[static_cast<std::size_t>(i)], i, s, states, dt, step_index, trimming);
    return;
  }
  for (const FcsChannel& ch : fcs.channels) {
    // FGFCSChannel::Execute: an off channel does not count frames; an on one runs every
    // exec_rate-th frame with a frame time of exec_rate dt.
    if (ch.enable >= 0 && s[ch.enable] == 0.0) continue;
    const int rate = std::max(1, ch.exec_rate);
    double& counter = states[ch.counter_state];
    if (counter >= rate) counter = 0.0;
    counter += 1.0;
    // In a trim every channel runs each frame (FGFCSChannel::Execute).
    if (counter < rate && !trimming) continue;
    const double h = dt * rate;
    for (int i = ch.first; i < ch.first + ch.count; ++i)
      run_component(fcs, fcs.components[static_cast<std::size_t>(i)], i, s, states, h, step_index, trimming);
  }
}

}  // namespace fdmkit

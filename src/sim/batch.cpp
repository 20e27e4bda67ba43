#include "fdmkit/sim/batch.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "fdmkit/io/error.hpp"
#include "fdmkit/math/nearest_name.hpp"

namespace fdmkit {

void parallel_blocks(std::size_t n, int threads,
                     const std::function<void(std::size_t, std::size_t)>& fn) {
  if (n == 0) return;
  std::size_t t = threads > 0 ? static_cast<std::size_t>(threads)
                              : std::max(1u, std::thread::hardware_concurrency());
  t = std::min(t, n);
  if (t == 1) {
    fn(0, n);
    return;
  }
  std::exception_ptr first;
  std::mutex m;
  std::vector<std::thread> pool;
  pool.reserve(t);
  for (std::size_t k = 0; k < t; ++k) {
    const std::size_t b = n * k / t, e = n * (k + 1) / t;
    pool.emplace_back([&, b, e] {
      try {
        fn(b, e);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!first) first = std::current_exception();
      }
    });
  }
  for (auto& th : pool) th.join();
  if (first) std::rethrow_exception(first);
}

const std::vector<std::string>& batch_default_channels() {
  static const std::vector<std::string> names{
      "time_s",  "lat_deg", "lon_deg", "alt_msl_m", "x_north_m", "y_east_m", "climb_rate_mps", "phi_deg",
      "theta_deg", "psi_deg", "p_degps", "q_degps", "r_degps",  "tas_mps",  "alpha_deg",      "beta_deg"};
  return names;
}

namespace {

// The channels of a batch, refused before any run starts when a name is not one of the model's
// (with the nearest name: alt_msl -> alt_msl_m).
std::vector<Channel> batch_channels(const AircraftModel& model, const std::vector<std::string>& names) {
  std::vector<Channel> all = model_channels(model);
  if (names.empty()) return all;
  std::vector<std::string> known;
  for (const Channel& c : all) known.push_back(c.name);
  std::vector<Channel> out;
  for (const std::string& n : names) {
    const auto it = std::find(known.begin(), known.end(), n);
    if (it == known.end())
      throw ModelError("", 0, "channels", "unknown channel '" + n + "' for aircraft '" + model.name + "'" +
                                              did_you_mean(n, known) + " (fdmkit.channels(aircraft) lists them)");
    out.push_back(all[static_cast<std::size_t>(it - known.begin())]);
  }
  return out;
}

// A sample every k steps: record_every, or record_every_s when given (a whole number of steps).
int record_stride(const BatchOptions& o, double dt_s) {
  if (o.record_every_s == 0.0) {
    if (o.record_every < 1) throw ModelError("", 0, "record_every", "expected an integer >= 1");
    return o.record_every;
  }
  if (o.record_every != 1) throw ModelError("", 0, "record_every_s", "give record_every or record_every_s, not both");
  if (!(o.record_every_s > 0.0) || !std::isfinite(o.record_every_s))
    throw ModelError("", 0, "record_every_s", fmt::format("expected a time > 0 s (a whole number of steps of dt_s = {:g} s), got {:g} s",
                                                          dt_s, o.record_every_s));
  const double k = std::round(o.record_every_s / dt_s);
  if (k < 1.0 || k > 1e9 ||
      std::abs(k * dt_s - o.record_every_s) > 1e-9 * o.record_every_s)
    throw ModelError("", 0, "record_every_s", fmt::format("expected a whole number of steps of dt_s = {:g} s, got {:g} s",
                                                          dt_s, o.record_every_s));
  return static_cast<int>(k);
}

// The scenario a batch run is equivalent to: the same model, environment, inputs and integrator.
Scenario batch_scenario(const AircraftModelPtr& model, const Environment& env,
                        const InputSchedule* schedule, double dt, const BatchOptions& o) {
  Scenario s;
  s.name = "batch";
  s.aircraft = model;
  s.env = env;
  if (schedule) s.inputs = *schedule;
  s.dt = dt;
  s.integrator = o.integrator;
  s.tolerance = o.tolerance;
  s.stop_below_alt_msl = o.stop_below_alt_msl;
  s.ground_alt_msl = o.ground_alt_msl;
  return s;
}

}  // namespace

BatchResult simulate_batch(const AircraftModelPtr& model, const Environment& env,
                           std::span<const State> initial_states, const BatchInputs& inputs,
                           double dt_s, std::int64_t steps, const BatchOptions& o) {
  const std::size_t n = initial_states.size();
  if (!model) throw ModelError("", 0, "model", "simulate_batch needs an aircraft model");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw ModelError("", 0, "dt_s", "expected a time step > 0");
  if (steps < 0) throw ModelError("", 0, "steps", "expected a step count >= 0");
  const int every = record_stride(o, dt_s);
  if (o.threads < 0) throw ModelError("", 0, "threads", "expected 0 (all cores) or a positive count");
  if (!(inputs.base.size() == 1 || inputs.base.size() == n))
    throw ModelError("", 0, "controls", "expected 1 set of controls or one per run (" + std::to_string(n) +
                                            "), got " + std::to_string(inputs.base.size()));
  if (!(o.turbulence_streams.empty() || o.turbulence_streams.size() == n))
    throw ModelError("", 0, "turbulence_streams", "expected none or one per run (" + std::to_string(n) + ")");

  for (std::size_t i = 0; i < n; ++i)
    if (!initial_states[i].conforms(model->layout))
      throw ModelError("", 0, "initial_states", "state " + std::to_string(i) + " has " +
                                                    std::to_string(initial_states[i].x.size()) + " continuous and " +
                                                    std::to_string(initial_states[i].d.size()) + " discrete values; this aircraft's layout has " +
                                                    std::to_string(model->layout.continuous) + " and " +
                                                    std::to_string(model->layout.discrete));
  BatchResult r;
  const std::vector<Channel> channels = batch_channels(*model, o.channels);
  for (const Channel& c : channels) r.channels.emplace_back(c.name);
  const std::size_t nc = channels.size();
  r.runs = n;
  r.samples = static_cast<std::size_t>(steps / every) + 1;
  r.time_s.resize(r.samples);
  for (std::size_t k = 0; k < r.samples; ++k)
    r.time_s[k] = static_cast<double>(static_cast<std::int64_t>(k) * every) * dt_s;
  r.data.assign(n * r.samples * nc, std::numeric_limits<double>::quiet_NaN());
  r.final_states.resize(n);
  r.status.assign(n, StepStatus::Ok);
  r.steps_taken.assign(n, 0);

  const Scenario scen = batch_scenario(model, env, inputs.schedule, dt_s, o);
  parallel_blocks(n, o.threads, [&](std::size_t begin, std::size_t end) {
    // One Simulation per thread, reused: reset() restores a fresh integrator and turbulence
    // stream; it is rebuilt only when a run needs another turbulence stream.
    Scenario local = scen;
    Simulation sim(local);
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint64_t stream = o.turbulence_streams.empty() ? 0 : o.turbulence_streams[i];
      if (sim.has_turbulence() && stream != local.turbulence_stream) {
        local.turbulence_stream = stream;
        sim = Simulation(local);
      }
      sim.reset();
      sim.set_state(initial_states[i]);
      sim.set_base_controls(inputs.base.size() == 1 ? inputs.base[0] : inputs.base[i]);
      const StartPoint origin = start_point(sim);
      double* row = r.data.data() + i * r.samples * nc;
      sample_channels(channels, sim, origin, row);
      StepStatus st = StepStatus::Ok;
      for (std::int64_t k = 1; k <= steps; ++k) {
        st = sim.step();
        if (st == StepStatus::NonFiniteState) break;  // never record the NaN state
        if (k % every == 0) sample_channels(channels, sim, origin, row + static_cast<std::size_t>(k / every) * nc);
        if (st != StepStatus::Ok) break;
      }
      r.status[i] = st;
      r.steps_taken[i] = sim.steps();
      r.final_states[i] = sim.state();
    }
  });
  return r;
}

SimulationBatch::SimulationBatch(const Scenario& scenario, std::size_t n, int threads)
    : scenario_(scenario), scenario_base_(scenario.base_controls), threads_(threads) {
  if (n == 0) throw ModelError(scenario.source_file, 0, "n", "expected at least one simulation");
  if (threads < 0) throw ModelError("", 0, "threads", "expected 0 (all cores) or a positive count");
  sims_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    scenario_.turbulence_stream = scenario.turbulence_stream + i;
    sims_.emplace_back(scenario_);
    streams_.push_back(scenario_.turbulence_stream);
  }
  origins_.assign(n, start_point(sims_[0]));
  base_.assign(n, scenario.base_controls);
  status_.assign(n, StepStatus::Ok);
  pool_ = std::make_unique<BlockPool>(static_cast<int>(std::min<std::size_t>(
      n, static_cast<std::size_t>(threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))))));
}

void SimulationBatch::reset() {
  for (std::size_t i = 0; i < sims_.size(); ++i) reset(i);
}

void SimulationBatch::reset(std::size_t i) {
  sims_.at(i).reset();
  base_[i] = scenario_base_;
  sims_[i].set_base_controls(base_[i]);
  origins_[i] = start_point(sims_[i]);
  status_[i] = StepStatus::Ok;
}

void SimulationBatch::set_state(std::size_t i, const State& x) {
  reset(i);
  sims_[i].set_state(x);
  origins_[i] = start_point(sims_[i]);
  status_[i] = StepStatus::Ok;
}

void SimulationBatch::set_turbulence_stream(std::size_t i, std::uint64_t stream) {
  scenario_.turbulence_stream = stream;
  sims_.at(i) = Simulation(scenario_);
  streams_[i] = stream;
  reset(i);
}

void SimulationBatch::set_control(Control c, const double* values, std::size_t stride) {
  for (std::size_t i = 0; i < sims_.size(); ++i) {
    base_[i][c] = values[i * stride];
    sims_[i].set_base_controls(base_[i]);
  }
}

void SimulationBatch::step(int k) {
  // Below ~64 run-steps waking the workers costs more than it saves.
  const int threads = (sims_.size() * static_cast<std::size_t>(std::max(k, 0)) < 64) ? 1 : pool_->threads();
  pool_->run(sims_.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      for (int s = 0; s < k && status_[i] == StepStatus::Ok; ++s) status_[i] = sims_[i].step();
    }
  }, threads);
}

void SimulationBatch::sample(const std::vector<Channel>& channels, double* out) const {
  for (std::size_t i = 0; i < sims_.size(); ++i)
    sample_channels(channels, sims_[i], origins_[i], out + i * channels.size());
}

}  // namespace fdmkit

// Core benchmarks: derivatives(), one RK4 step, a table look-up and a whole 30 s NESC case 1 run.
// Run with `make bench`; the counters report evaluations or steps per second.
#include <benchmark/benchmark.h>

#include <string>

#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace {

using namespace fdmkit;

const std::string kRoot = FDMKIT_SOURCE_DIR_BENCH;

Scenario load(const std::string& rel) { return prepare(load_scenario(kRoot + "/" + rel)); }

void BM_Derivatives(benchmark::State& st, const char* scenario) {
  const Scenario s = load(scenario);
  const State x = Simulation(s).state();  // the model's layout, settled
  Workspace ws(*s.aircraft);
  StateDerivative xdot(s.aircraft->layout);
  for (auto _ : st) {
    derivatives(*s.aircraft, s.env, x, s.base_controls, 0.0, ws, xdot);
    benchmark::DoNotOptimize(xdot);
  }
  st.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Derivatives, nesc_sphere_wgs84, "scenarios/nesc/atmos_06.toml");
BENCHMARK_CAPTURE(BM_Derivatives, aerosonde_flat, "scenarios/aerosonde_cruise.toml");
BENCHMARK_CAPTURE(BM_Derivatives, f16_case11, "scenarios/nesc/atmos_11.toml");
BENCHMARK_CAPTURE(BM_Derivatives, c172_cruise, "scenarios/c172_cruise.toml");
BENCHMARK_CAPTURE(BM_Derivatives, b737_cruise, "scenarios/b737_cruise.toml");

void BM_Rk4Step(benchmark::State& st, const char* scenario) {
  Scenario s = load(scenario);
  s.integrator = IntegratorKind::RK4;
  s.output.file.clear();
  Simulation sim(s);
  for (auto _ : st) {
    if (sim.time() > s.duration) sim.reset();
    sim.step();
  }
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Rk4Step, nesc_sphere_wgs84, "scenarios/nesc/atmos_06.toml");
BENCHMARK_CAPTURE(BM_Rk4Step, aerosonde_flat, "scenarios/aerosonde_cruise.toml");
BENCHMARK_CAPTURE(BM_Rk4Step, f16_case11, "scenarios/nesc/atmos_11.toml");
BENCHMARK_CAPTURE(BM_Rk4Step, c172_cruise, "scenarios/c172_cruise.toml");
BENCHMARK_CAPTURE(BM_Rk4Step, b737_cruise, "scenarios/b737_cruise.toml");

void BM_TableLookup3D(benchmark::State& st) {
  std::vector<std::vector<double>> bp(3);
  std::vector<double> values;
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < 20; ++i) bp[d].push_back(i);
  for (int i = 0; i < 20 * 20 * 20; ++i) values.push_back(i * 0.001);
  const Table t(bp, values);
  double x[3] = {3.3, 7.7, 12.1};
  bool clamped = false;
  for (auto _ : st) {
    x[0] += 1e-9;
    benchmark::DoNotOptimize(t.lookup(x, clamped));
  }
  st.counters["lookups_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TableLookup3D);

// NESC case 1: 30 s at the scenario's 5 ms step (6000 RK4 steps), no output.
void BM_NescCase1Run(benchmark::State& st) {
  Scenario s = load("scenarios/nesc/atmos_01.toml");
  s.output.file.clear();
  long steps = 0;
  for (auto _ : st) {
    Simulation sim(s);
    sim.run(s.duration);
    steps += sim.steps();
    benchmark::DoNotOptimize(sim.state());
  }
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  st.counters["realtime_factor"] = benchmark::Counter(static_cast<double>(steps) * s.dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_NescCase1Run)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

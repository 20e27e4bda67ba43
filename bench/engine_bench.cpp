// Engine benchmarks: one RK4 step of the piston-propeller and turbofan test aircraft through a
// throttle step (tests/data/piston_step.toml, turbofan_step.toml), and a derivatives() call of
// each. Run with `make bench` or `build/fdmkit_bench --benchmark_filter=Engine`.
#include <benchmark/benchmark.h>

#include <string>

#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace {

using namespace fdmkit;

const std::string kData = std::string(FDMKIT_SOURCE_DIR_BENCH) + "/tests/data/";

void BM_EngineStep(benchmark::State& st, const char* scenario) {
  const Scenario s = prepare(load_scenario(kData + scenario));
  Simulation sim(s);
  for (auto _ : st) {
    if (sim.time() >= s.duration) sim.reset();
    sim.step();
  }
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_EngineStep, piston, "piston_step.toml");
BENCHMARK_CAPTURE(BM_EngineStep, turbofan, "turbofan_step.toml");

void BM_EngineDerivatives(benchmark::State& st, const char* scenario) {
  const Scenario s = prepare(load_scenario(kData + scenario));
  const Simulation sim(s);
  const State x = sim.state();
  Workspace ws;
  StateDerivative xdot;
  for (auto _ : st) {
    derivatives(*s.aircraft, s.env, x, s.base_controls, 0.0, ws, xdot);
    benchmark::DoNotOptimize(xdot);
  }
  st.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_EngineDerivatives, piston, "piston_step.toml");
BENCHMARK_CAPTURE(BM_EngineDerivatives, turbofan, "turbofan_step.toml");

}  // namespace

// DAVE-ML benchmarks: derivatives() of the NESC F-16 (aero and thrust tapes, and with the
// autopilot tape), and one evaluation of the F-16 aero tape alone.
#include <benchmark/benchmark.h>

#include <string>

#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace {

using namespace fdmkit;

void BM_F16Derivatives(benchmark::State& st, const char* scenario) {
  const Scenario s = prepare(load_scenario(std::string(FDMKIT_SOURCE_DIR_BENCH) + "/" + scenario));
  const State x = Simulation(s).state();  // the model's layout, settled
  Workspace ws;
  StateDerivative xdot;
  for (auto _ : st) {
    derivatives(*s.aircraft, s.env, x, s.base_controls, 0.0, ws, xdot);
    benchmark::DoNotOptimize(xdot);
  }
  st.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_F16Derivatives, f16_case11, "scenarios/nesc/atmos_11.toml");
BENCHMARK_CAPTURE(BM_F16Derivatives, f16_autopilot_case13p1, "scenarios/nesc/atmos_13p1.toml");

void BM_F16AeroTape(benchmark::State& st) {
  const Scenario s = prepare(load_scenario(std::string(FDMKIT_SOURCE_DIR_BENCH) + "/scenarios/nesc/atmos_11.toml"));
  const DaveBlock& aero = *s.aircraft->daveml->aero;
  DaveProgram::Values v;
  std::copy(aero.defaults.begin(), aero.defaults.end(), v.begin());
  v[aero.program->find("vt")] = 565.7;
  v[aero.program->find("alpha")] = 2.64;
  v[aero.program->find("el")] = -3.2;
  for (auto _ : st) {
    aero.program->evaluate(v.data());
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_F16AeroTape);

}  // namespace

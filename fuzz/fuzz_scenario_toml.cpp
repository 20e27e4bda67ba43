// Fuzzes the scenario format: TOML text -> compile_scenario -> a Simulation and a few steps.
// The aircraft named by the scenario is loaded from the bundled files, so paths are resolved
// against scenarios/nesc and, when that names no file, against scenarios/ (the seeds live in both).
#include <cstdint>
#include <string>

#include "fdmkit/analysis/trim.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "fuzz_common.hpp"

using namespace fdmkit;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string nesc = fuzz::source_dir() + "/scenarios/nesc";
  static const std::string top = fuzz::source_dir() + "/scenarios";
  const std::string file = nesc + "/fuzz_input.toml";
  Scenario s;
  try {
    const toml::table t = parse_toml_string(fuzz::as_text(data, size), file);
    try {
      s = prepare(compile_scenario(t, file, nesc));
    } catch (const ModelError& e) {
      if (e.key() != "aircraft") throw;
      s = prepare(compile_scenario(t, top + "/fuzz_input.toml", top));
    }
  } catch (const ModelError&) {
    return 0;  // the message may name the scenario or the aircraft file it loads
  } catch (const TrimError&) {
    return 0;  // a [trim] that cannot be met: a reported failure, not a crash
  }
  // A few steps (the adaptive integrator may take up to a million substeps per step at absurd
  // tolerances, so it steps once).
  Simulation sim(s);
  const int steps = (s.integrator == IntegratorKind::RK45) ? 1 : 5;
  for (int i = 0; i < steps; ++i)
    if (sim.step() != StepStatus::Ok) break;
  (void)sim.evaluate_now();
  return 0;
}

// Fuzzes the JSBSim aircraft reader and compiler: XML text -> load_jsbsim_aircraft (metrics, mass,
// contacts, functions, tables, flight-control channels) -> one evaluation of the whole tape at
// the defaults and one frame of its flight-control system. Bad input may only be rejected with a
// ModelError naming the file; a file that loads must evaluate without a crash.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "fdmkit/dynamics/fcs_run.hpp"
#include "fdmkit/io/jsbsim_aircraft.hpp"
#include "fuzz_common.hpp"

using namespace fdmkit;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The reader reads files (it looks system files up beside them): one file per process.
  static const std::string file = (std::filesystem::temp_directory_path() /
                                   ("fdmkit_fuzz_jsbsim_" + std::to_string(getpid())) / "fuzz.xml").string();
  static const bool made = std::filesystem::create_directories(std::filesystem::path(file).parent_path()) || true;
  (void)made;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  JsbsimLoadOptions o;
  o.allow_unsupported = size % 2 == 0;  // both: unsupported elements as errors and as notices
  AircraftModelPtr model;
  try {
    model = load_jsbsim_aircraft(file, o).model;
  } catch (const ModelError& e) {
    fuzz::check_error(e, file);
    return 0;
  }
  const JsbsimModel& jm = *model->jsbsim;
  std::vector<double> v = jm.defaults;
  v.resize(DaveProgram::kMaxSlots, 0.0);
  jm.program->evaluate_range(v.data(), 0, jm.aero_end);
  if (jm.fcs) {
    std::vector<double> states(static_cast<std::size_t>(jm.fcs->state_count) + 1, 0.0);
    fcs_reset(*jm.fcs, v.data(), states.data());
    fcs_run(*jm.fcs, v.data(), states.data(), jm.fcs->prepared_dt, 0);
  }
  return 0;
}

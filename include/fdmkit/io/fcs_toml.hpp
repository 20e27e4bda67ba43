#pragma once
// The flight-control system of an fdmkit aircraft in TOML (docs/aircraft-format.md, [fcs]):
// [[fcs.signal]] declarations and [[fcs.component]] entries with JSBSim's component library
// (docs/fcs.md), in an aircraft file, in a systems file named by `fcs_file`, or attached by a
// scenario's [fcs] section. Names are bound at load: declared signals, component outputs, the
// model's output channels (phi_deg, alt_msl_m ...), pilot_<channel> inputs and
// <channel>_cmd_<unit> commands. Errors name the file, the component and the key.
#include <memory>
#include <string>

#include <toml++/toml.h>

#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/model/aircraft_model.hpp"

namespace fdmkit {

// Reads an FCS table: `section` is the [fcs] table of an aircraft file or a whole systems file.
// `model` is the aircraft it flies (its channels are what sources can name).
std::shared_ptr<const NativeFcs> parse_fcs(TomlSection& section, const AircraftModel& model);
std::shared_ptr<const NativeFcs> load_fcs_file(const std::string& path, const AircraftModel& model);

// A copy of `fcs` with the declared signals' initial values set by `set` (a scenario's [fcs.set]:
// name = value); any other name is an error.
std::shared_ptr<const NativeFcs> apply_fcs_settings(TomlSection& set, std::shared_ptr<const NativeFcs> fcs);

// A copy of `model` flying `fcs`, with its state layout reassigned.
AircraftModelPtr attach_fcs(const AircraftModelPtr& model, std::shared_ptr<const NativeFcs> fcs);

// The boundary names the FCS binds besides channels: pilot_<channel> (and pilot_<angle>_deg)
// and the commands <name>_cmd_<unit>, with their control and scale to SI.
struct FcsControlName {
  std::string name;
  int control;
  double scale;  // command: SI = scale * signal; pilot: signal = SI / scale
};
const std::vector<FcsControlName>& fcs_command_names();
const std::vector<FcsControlName>& fcs_pilot_names();

}  // namespace fdmkit

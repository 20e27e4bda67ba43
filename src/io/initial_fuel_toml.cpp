// A scenario's [initial.fuel]: the fuel each tank starts with, by tank name (docs/scenario-format.md).
#include <memory>

#include "fdmkit/dynamics/mass_state.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fuel_toml.hpp"

namespace fdmkit {

AircraftModelPtr apply_initial_fuel(TomlSection& sec, const AircraftModelPtr& model) {
  std::string names;
  for (const auto& t : model->tanks) names += (names.empty() ? "" : ", ") + t.name;
  if (names.empty()) names = "none (the aircraft file has no [[tank]])";
  auto copy = std::make_shared<AircraftModel>(*model);
  for (auto& t : copy->tanks)
    if (auto kg = fuel_amount(sec, t.name, t.capacity, "tank '" + t.name + "' holds")) t.initial = *kg;
  for (const std::string& key : sec.keys()) {
    bool known = false;
    for (const auto& t : copy->tanks) known |= key.rfind(t.name + "_", 0) == 0;
    if (!known)
      sec.fail(key, "unknown tank in '" + key + "'; expected <tank>_kg (or _lbm, _slug) or <tank>_frac, "
                    "the aircraft's tanks: " + names);
  }
  sec.reject_unknown();
  std::vector<double> fuel(copy->tanks.size());
  for (std::size_t i = 0; i < copy->tanks.size(); ++i) fuel[i] = copy->tanks[i].initial;
  copy->mass = loaded_mass_properties(*copy, fuel);
  validate_mass_properties(copy->mass, sec.file(), sec.line());
  return copy;
}

}  // namespace fdmkit

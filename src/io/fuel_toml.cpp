// [[tank]] and [[point_mass]] of an aircraft file (docs/aircraft-format.md).
#include "fuel_toml.hpp"

#include <algorithm>
#include <cmath>

#include "fdmkit/dynamics/mass_state.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/error.hpp"

namespace fdmkit {
namespace {

// Standard fuel densities for weight and balance: the FAA's standard weights of 6.0 lb per US
// gallon for aviation gasoline and 6.7 lb per US gallon for jet (turbine) fuel (FAA-H-8083-30,
// Aviation Maintenance Technician Handbook - General, ch. 4 "Weight and Balance"; the FAA's
// Aircraft Weight and Balance Handbook FAA-H-8083-1 uses the same). They are 0.719 and 0.803 kg/L,
// within ASTM D1655's 775-840 kg/m^3 at 15 C for Jet A / Jet A-1. A measured density (the fuel
// slip's) can be given instead with density_kgpm3.
struct FuelType {
  const char* name;
  double density;  // kg/m^3
};
constexpr double kUsGallon = 3.785411784e-3;  // m^3, exact (231 in^3)
constexpr double kLbm = 0.45359237;           // kg, exact
const FuelType kFuelTypes[] = {
    {"avgas_100ll", 6.0 * kLbm / kUsGallon},
    {"jet_a", 6.7 * kLbm / kUsGallon},
    {"jet_a1", 6.7 * kLbm / kUsGallon},
};

std::string fuel_type_list() {
  std::string s;
  for (const auto& f : kFuelTypes) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

Mat3 inertia_from_keys(TomlSection& sec) {
  const double ixx = sec.quantity("ixx", Dim::Inertia).value_or(0.0);
  const double iyy = sec.quantity("iyy", Dim::Inertia).value_or(0.0);
  const double izz = sec.quantity("izz", Dim::Inertia).value_or(0.0);
  const double ixy = sec.quantity("ixy", Dim::Inertia).value_or(0.0);
  const double ixz = sec.quantity("ixz", Dim::Inertia).value_or(0.0);
  const double iyz = sec.quantity("iyz", Dim::Inertia).value_or(0.0);
  Mat3 I;
  I << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;  // products positive as in [mass]
  return I;
}

PointMass parse_point_mass(TomlSection& sec) {
  PointMass p;
  p.name = sec.require_string("name");
  p.mass = sec.require_quantity("mass", Dim::Mass);
  if (!(p.mass > 0.0))
    sec.fail(sec.quantity_key("mass", Dim::Mass), "expected a mass > 0, got " + std::to_string(p.mass) + " kg");
  p.position_B = sec.require_vec3_quantity("position", Dim::Length);
  p.inertia_B = inertia_from_keys(sec);
  // Its own inertia may be zero (a point) but not indefinite.
  const Eigen::SelfAdjointEigenSolver<Mat3> es(p.inertia_B);
  if (es.eigenvalues().minCoeff() < -1e-12 * std::max(1.0, es.eigenvalues().maxCoeff()))
    sec.fail("ixx_kgm2", "the point mass's own inertia is not positive semi-definite");
  sec.string("description");
  sec.reject_unknown();
  return p;
}

// The engines named in `feeds` (default: all), one flag per engine.
std::vector<bool> parse_feeds(TomlSection& sec, const std::vector<Engine>& engines) {
  const auto names = sec.strings("feeds");
  if (!names) return std::vector<bool>(engines.size(), true);
  std::vector<bool> mask(engines.size(), false);
  for (const std::string& n : *names) {
    int found = -1, count = 0;
    for (std::size_t e = 0; e < engines.size(); ++e)
      if (engines[e].name == n) {
        found = static_cast<int>(e);
        ++count;
      }
    if (count == 0) {
      std::string known;
      for (const auto& e : engines) known += (known.empty() ? "" : ", ") + e.name;
      sec.fail("feeds", "unknown engine '" + n + "'; the [[engine]] names are: " +
                            (known.empty() ? "(no engines)" : known));
    }
    if (count > 1) sec.fail("feeds", "the engine name '" + n + "' is shared by " + std::to_string(count) +
                                         " [[engine]] sections: give each engine its own name");
    mask[static_cast<std::size_t>(found)] = true;
  }
  return mask;
}

FuelTank parse_tank(TomlSection& sec, const std::vector<Engine>& engines) {
  FuelTank t;
  t.name = sec.require_string("name");
  const bool by_mass = sec.has_quantity("capacity");
  const bool by_volume = sec.has_quantity("volume");
  if (by_mass == by_volume)
    sec.fail("capacity_kg", by_mass ? "give the capacity once: capacity_kg (a mass) or volume_l (with fuel or density_kgpm3)"
                                    : "missing required key: the usable fuel as capacity_kg (units: kg, slug, lbm) or "
                                      "volume_l (units: m3, l, usgal, impgal) with fuel or density_kgpm3");
  if (by_mass) {
    t.capacity = sec.require_quantity("capacity", Dim::Mass);
    if (sec.has("fuel") || sec.has_quantity("density"))
      sec.fail(sec.has("fuel") ? "fuel" : sec.quantity_key("density", Dim::Density),
               "a fuel type or density converts a volume_*; with capacity_kg give neither");
    if (!(t.capacity > 0.0))
      sec.fail(sec.quantity_key("capacity", Dim::Mass), "expected a capacity > 0, got " + std::to_string(t.capacity) + " kg");
  } else {
    const double volume = sec.require_quantity("volume", Dim::Volume);
    if (!(volume > 0.0))
      sec.fail(sec.quantity_key("volume", Dim::Volume), "expected a volume > 0, got " + std::to_string(volume) + " m^3");
    const auto fuel = sec.string("fuel");
    const auto density = sec.quantity("density", Dim::Density);
    double rho = 0.0;
    if (fuel && density) sec.fail("fuel", "give the fuel type or its density, not both");
    if (fuel) {
      const auto it = std::find_if(std::begin(kFuelTypes), std::end(kFuelTypes),
                                   [&](const FuelType& f) { return *fuel == f.name; });
      if (it == std::end(kFuelTypes))
        sec.fail("fuel", "unknown fuel '" + *fuel + "'; expected one of " + fuel_type_list() + " (or density_kgpm3)");
      rho = it->density;
    } else if (density) {
      rho = *density;
      if (!(rho > 0.0)) sec.fail(sec.quantity_key("density", Dim::Density), "expected a density > 0");
    } else {
      sec.fail("fuel", "a volume needs the fuel type (" + fuel_type_list() + ") or density_kgpm3 to give a mass");
    }
    t.capacity = volume * rho;
  }
  t.position_B = sec.require_vec3_quantity("position", Dim::Length);
  if (auto size = sec.vec3_quantity("size", Dim::Length)) {
    if (!(size->minCoeff() >= 0.0)) sec.fail(sec.quantity_key("size", Dim::Length), "expected box dimensions >= 0");
    t.size_B = *size;
  }
  t.initial = fuel_amount(sec, "initial", t.capacity, "the tank's capacity").value_or(t.capacity);
  t.feeds = parse_feeds(sec, engines);
  if (auto pr = sec.number("priority")) {
    if (!(*pr >= 0.0 && *pr <= 1000.0 && *pr == std::floor(*pr)))
      sec.fail("priority", "expected a whole number from 0 to 1000 (lower drains first)");
    t.priority = static_cast<int>(*pr);
  }
  // Fuel inertia per kilogram about the origin: the uniform box about its centroid, moved to O.
  const Vec3& d = t.size_B;
  const Vec3 own(d.y() * d.y() + d.z() * d.z(), d.x() * d.x() + d.z() * d.z(), d.x() * d.x() + d.y() * d.y());
  const Vec3& p = t.position_B;
  t.unit_inertia_O = Mat3(own.asDiagonal()) / 12.0 + p.squaredNorm() * Mat3::Identity() - p * p.transpose();
  sec.string("description");
  sec.reject_unknown();
  return t;
}

}  // namespace

std::optional<double> fuel_amount(TomlSection& sec, const std::string& base, double capacity,
                                  const std::string& what) {
  const std::string prefix = base + "_";
  std::string key;
  double value = 0.0;
  bool fraction = false;
  for (const std::string& k : sec.keys()) {
    if (k.rfind(prefix, 0) != 0) continue;
    const std::string suffix = k.substr(prefix.size());
    if (suffix.find('_') != std::string::npos) continue;  // another key sharing the prefix
    double to_kg = 0.0;
    if (suffix != "frac") {
      for (const auto& u : units_for(Dim::Mass))
        if (u.suffix == suffix) to_kg = u.to_si;
      if (to_kg == 0.0) sec.fail(k, "unknown unit '" + suffix + "' for " + base + "; expected one of: kg, slug, lbm, frac");
    }
    if (!key.empty()) sec.fail(k, "'" + base + "' is given twice (" + key + " and " + k + ")");
    key = k;
    fraction = suffix == "frac";
    value = sec.require_number(k) * (fraction ? 1.0 : to_kg);
  }
  if (key.empty()) return std::nullopt;
  if (fraction) {
    if (!(value >= 0.0 && value <= 1.0)) sec.fail(key, "expected a fraction of " + what + " in [0, 1], got " + std::to_string(value));
    return value * capacity;
  }
  if (!(value >= 0.0)) sec.fail(key, "expected a fuel mass >= 0, got " + std::to_string(value) + " kg");
  // A rounding margin for capacities given as volumes.
  if (value > capacity * (1.0 + 1e-12))
    sec.fail(key, "more fuel than " + what + ": " + std::to_string(value) + " kg > " + std::to_string(capacity) + " kg");
  return std::min(value, capacity);
}

void parse_fuel_and_payload(TomlSection& root, AircraftModel& model) {
  model.empty_mass = model.mass;
  for (auto& sec : root.sections("point_mass")) {
    PointMass p = parse_point_mass(sec);
    for (const auto& other : model.point_masses)
      if (other.name == p.name) sec.fail("name", "duplicate point mass name '" + p.name + "'");
    model.point_masses.push_back(std::move(p));
  }
  for (auto& sec : root.sections("tank")) {
    FuelTank t = parse_tank(sec, model.engines);
    for (const auto& other : model.tanks)
      if (other.name == t.name) sec.fail("name", "duplicate tank name '" + t.name + "'");
    model.tanks.push_back(std::move(t));
  }
  if (model.tanks.empty() && model.point_masses.empty()) return;  // [mass] is the whole aircraft
  std::vector<double> fuel(model.tanks.size());
  for (std::size_t i = 0; i < model.tanks.size(); ++i) fuel[i] = model.tanks[i].initial;
  model.mass = loaded_mass_properties(model, fuel);
  validate_mass_properties(model.mass, root.file(), root.line());
}

}  // namespace fdmkit

// fdmkit check AIRCRAFT.toml: validate a model and print its summary.
#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "cli_util.hpp"
#include "command_registry.hpp"
#include "file_kind_check.hpp"
#include "fdmkit/analysis/plausibility.hpp"
#include "fdmkit/analysis/static_derivatives.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/model/dave_program.hpp"

namespace fdmkit::cli {
namespace {

struct CheckArgs {
  std::string file;
  bool json = false;
};

// A DAVE-ML block's size: the file it came from, its variables, tables and static check cases.
struct DaveBlockSummary {
  std::string role, file;
  int variables = 0, tables = 0, check_cases = 0;
};

std::vector<DaveBlockSummary> dave_blocks(const AircraftModel& m) {
  std::vector<DaveBlockSummary> out;
  if (!m.daveml) return out;
  const auto add = [&](const char* role, const std::optional<DaveBlock>& b) {
    if (!b || !b->program) return;
    const DaveProgram& p = *b->program;
    out.push_back({role, p.file(), p.variable_count(), static_cast<int>(p.tables().size()),
                   static_cast<int>(p.static_shots().size())});
  };
  add("control", m.daveml->control);
  add("aero", m.daveml->aero);
  add("propulsion", m.daveml->propulsion);
  return out;
}

// Where a warning's quantity is written in the file: the first key of [aero.derivatives] (or
// [mass]) that starts with its name, e.g. Cm_q -> Cm_q_per_rad. Empty key and line 0 if none.
struct KeyLine {
  std::string key;
  int line = 0;
};

KeyLine key_of(const std::string& file, const std::string& quantity) {
  std::string section = "derivatives", prefix;
  if (quantity == "static_margin") prefix = "Cm_alpha_per_";
  else if (quantity == "inertia") section = "mass", prefix = "izz_";
  else if (quantity == "Cm_q" || quantity == "Cl_p" || quantity == "Cn_r" || quantity == "Cn_beta") prefix = quantity + "_per_";
  else return {};
  try {
    const toml::table t = parse_toml_file(file);
    const toml::table* sec = section == "mass" ? t["mass"].as_table() : t["aero"]["derivatives"].as_table();
    if (!sec) return {};
    const std::string path = section == "mass" ? "mass." : "aero.derivatives.";  // as errors name keys
    for (const auto& [k, node] : *sec)
      if (k.str().rfind(prefix, 0) == 0) return {path + std::string(k.str()), static_cast<int>(node.source().begin.line)};
  } catch (const std::exception&) {  // not TOML (the model loaded from elsewhere): no line
  }
  return {};
}

// A warning as fdmkit's errors read: file:line: key '...': what is wrong.
std::string warning_text(const std::string& file, const PlausibilityWarning& w, const KeyLine& at) {
  std::string s = file;
  if (at.line > 0) s += ":" + std::to_string(at.line);
  if (!at.key.empty()) s += ": key '" + at.key + "'";
  return s + ": " + w.message;
}

void check_command(const CheckArgs& a) {
  const AircraftModelPtr m = load_aircraft(a.file);
  const auto& mp = m->mass;
  const auto& r = m->reference;
  const PlausibilityReport plaus = check_plausibility(*m);
  const StaticDerivatives& sd = plaus.statics;
  nlohmann::json warnings = nlohmann::json::array();
  for (const auto& w : plaus.warnings) {
    const KeyLine at = key_of(a.file, w.quantity);
    const std::string text = warning_text(a.file, w, at);
    std::cerr << "fdmkit: warning: " << text << "\n";
    warnings.push_back({{"quantity", w.quantity}, {"key", at.key}, {"line", at.line}, {"message", text}});
  }
  const double AR = r.span > 0 ? r.span * r.span / r.area : 0.0;
  if (a.json) {
    nlohmann::json j;
    j["file"] = a.file;
    j["name"] = m->name;
    j["valid"] = true;
    j["mass_kg"] = mp.mass;
    j["cg_m"] = {mp.cg_B.x(), mp.cg_B.y(), mp.cg_B.z()};
    j["inertia_kgm2"] = {{"ixx", mp.inertia_B(0, 0)}, {"iyy", mp.inertia_B(1, 1)}, {"izz", mp.inertia_B(2, 2)},
                         {"ixy", -mp.inertia_B(0, 1)}, {"ixz", -mp.inertia_B(0, 2)}, {"iyz", -mp.inertia_B(1, 2)}};
    j["wing_area_m2"] = r.area;
    j["span_m"] = r.span;
    j["chord_m"] = r.chord;
    j["aspect_ratio"] = AR;
    j["aero_terms"] = m->aero.terms.size();
    j["aero_tables"] = m->aero.tables.size();
    j["engines"] = m->engines.size();
    j["gear_contacts"] = m->gear.size();
    nlohmann::json dave = nlohmann::json::array();
    for (const auto& b : dave_blocks(*m))
      dave.push_back({{"role", b.role}, {"file", b.file}, {"variables", b.variables}, {"tables", b.tables},
                      {"check_cases", b.check_cases}});
    if (!dave.empty()) j["daveml_blocks"] = dave;
    if (!m->tanks.empty() || !m->point_masses.empty()) {
      j["empty_mass_kg"] = m->empty_mass.mass;
      nlohmann::json tanks = nlohmann::json::array();
      for (const auto& t : m->tanks)
        tanks.push_back({{"name", t.name}, {"capacity_kg", t.capacity}, {"initial_kg", t.initial}});
      j["tanks"] = tanks;
      nlohmann::json points = nlohmann::json::array();
      for (const auto& p : m->point_masses) points.push_back({{"name", p.name}, {"mass_kg", p.mass}});
      j["point_masses"] = points;
    }
    j["cl_alpha_per_rad"] = sd.cl_alpha;
    j["cm_alpha_per_rad"] = sd.cm_alpha;
    j["cn_alpha_per_rad"] = sd.cn_alpha;
    if (sd.valid) {
      j["static_margin_frac_chord"] = sd.static_margin;  // -Cm_alpha / CL_alpha = -dCm/dCL
      j["neutral_point_x_m"] = sd.neutral_point_x_m;
    }
    j["cm_q_per_rad"] = plaus.cm_q;
    j["cl_p_per_rad"] = plaus.cl_p;
    j["cn_r_per_rad"] = plaus.cn_r;
    j["cn_beta_per_rad"] = plaus.cn_beta;
    j["warnings"] = warnings;
    print_json(j);
    return;
  }
  std::cout << fmt::format("{}: {} - valid\n", a.file, m->name);
  std::cout << fmt::format("  mass            {:.4g} kg, CG [{:.4g}, {:.4g}, {:.4g}] m\n", mp.mass, mp.cg_B.x(),
                           mp.cg_B.y(), mp.cg_B.z());
  std::cout << fmt::format("  inertia         Ixx {:.5g}, Iyy {:.5g}, Izz {:.5g}, Ixz {:.5g} kg m^2\n",
                           mp.inertia_B(0, 0), mp.inertia_B(1, 1), mp.inertia_B(2, 2), -mp.inertia_B(0, 2));
  if (!m->tanks.empty() || !m->point_masses.empty()) {
    double fuel = 0.0, capacity = 0.0, payload = 0.0;
    for (const auto& t : m->tanks) {
      fuel += t.initial;
      capacity += t.capacity;
    }
    for (const auto& p : m->point_masses) payload += p.mass;
    std::cout << fmt::format("  loading         empty {:.4g} kg + point masses {:.4g} kg ({}) + fuel {:.4g} kg of "
                             "{:.4g} kg in {} tanks\n",
                             m->empty_mass.mass, payload, m->point_masses.size(), fuel, capacity, m->tanks.size());
  }
  std::cout << fmt::format("  reference       S {:.4g} m^2, b {:.4g} m, c {:.4g} m, AR {:.3g}\n", r.area, r.span,
                           r.chord, AR);
  if (m->jsbsim)
    std::cout << fmt::format("  aerodynamics    JSBSim functions: {} properties, {} instructions, {} tables; engines: {}\n",
                             std::count_if(m->jsbsim->names.begin(), m->jsbsim->names.end(), [](const std::string& n) { return !n.empty(); }),
                             m->jsbsim->program->tape_size(), m->jsbsim->program->tables().size(), m->engines.size());
  else if (m->daveml && m->daveml->aero)
    std::cout << fmt::format("  aerodynamics    from DAVE-ML (below); native engines: {}\n", m->engines.size());
  else
    std::cout << fmt::format("  aerodynamics    {} terms, {} tables; engines: {}\n", m->aero.terms.size(),
                             m->aero.tables.size(), m->engines.size());
  for (const auto& b : dave_blocks(*m))
    std::cout << fmt::format("  DAVE-ML {:<10} {} variables, {} tables, {} check cases ({})\n", b.role, b.variables,
                             b.tables, b.check_cases, b.file);
  if (!m->gear.empty()) {
    std::string names;
    for (const auto& g : m->gear) names += (names.empty() ? "" : ", ") + g.name;
    std::cout << fmt::format("  landing gear    {} contact points: {}\n", m->gear.size(), names);
  }
  std::cout << fmt::format("  lift slope      CL_alpha = {:.4f} /rad (alpha 0, Mach 0.2, sea level)\n", sd.cl_alpha);
  if (sd.valid)
    std::cout << fmt::format("  static margin   h_n - h = -Cm_alpha / CL_alpha = {:.3f} chords (Cm_alpha {:.4f} /rad), "
                             "neutral point x = {:.4g} m\n",
                             sd.static_margin, sd.cm_alpha, sd.neutral_point_x_m);
  else
    std::cout << "  static margin   not defined (no lift slope or no chord)\n";
  if (!plaus.warnings.empty())
    std::cout << fmt::format("  warnings        {} (printed to stderr)\n", plaus.warnings.size());
}

const RegisterCommand reg{"check", [](CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  auto* sub = app.add_subcommand("check", "Validate an aircraft file and print its summary");
  sub->add_option("aircraft", args->file, "Aircraft file (TOML)")
      ->required()
      ->check(CLI::ExistingFile)
      ->check(file_of_kind({FileKind::Aircraft}, "check"));
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->callback([args] { check_command(*args); });
}};

}  // namespace
}  // namespace fdmkit::cli

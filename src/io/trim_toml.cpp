#include "fdmkit/io/trim_toml.hpp"

#include <filesystem>

#include "fdmkit/io/scenario_toml.hpp"

namespace fdmkit {

std::optional<TrimRequest> parse_trim_section(TomlSection& root) {
  auto sec = root.section("trim");
  if (!sec) return std::nullopt;
  TrimRequest req;
  const std::string kind = sec->string("kind").value_or("straight_level");
  const auto k = trim_kind_from_name(kind);
  if (!k)
    sec->fail("kind", "unknown trim kind '" + kind +
                          "'; expected straight_level, climb, level_turn, pullup, steady_sideslip or on_ground");
  req.kind = *k;

  int speeds = 0;
  if (auto v = sec->quantity("tas", Dim::Speed)) { req.airspeed_kind = AirspeedKind::Tas; req.airspeed = *v; ++speeds; }
  if (auto v = sec->quantity("cas", Dim::Speed)) { req.airspeed_kind = AirspeedKind::Cas; req.airspeed = *v; ++speeds; }
  if (auto v = sec->quantity("eas", Dim::Speed)) { req.airspeed_kind = AirspeedKind::Eas; req.airspeed = *v; ++speeds; }
  if (auto v = sec->number("mach")) { req.airspeed_kind = AirspeedKind::Mach; req.airspeed = *v; ++speeds; }
  if (req.kind != TrimKind::OnGround) {
    const std::string once = "give the airspeed once: tas_*, cas_*, eas_* (e.g. tas_mps, cas_kt) or mach";
    if (speeds == 0) sec->fail_missing("tas_mps", once);  // names a misspelt tsa_mps
    if (speeds != 1) sec->fail("tas_mps", once);
    if (!(req.airspeed > 0.0)) sec->fail("tas_mps", "expected an airspeed > 0");
  }
  req.alt_msl_m = sec->quantity("alt_msl", Dim::Length);
  req.heading_rad = sec->quantity("heading", Dim::Angle);

  const auto only_for = [&](TrimKind want, const char* key, bool present) {
    if (present && req.kind != want)
      sec->fail(key, "only for kind = \"" + std::string(trim_kind_name(want)) + "\"");
  };
  req.flight_path_rad = sec->quantity("flight_path", Dim::Angle);
  req.climb_rate_mps = sec->quantity("climb_rate", Dim::Speed);
  only_for(TrimKind::Climb, "flight_path_deg", req.flight_path_rad || req.climb_rate_mps);
  if (req.kind == TrimKind::Climb && req.flight_path_rad.has_value() == req.climb_rate_mps.has_value())
    sec->fail("flight_path_deg", "a climb needs exactly one of flight_path_deg or climb_rate_mps");
  req.bank_rad = sec->quantity("bank", Dim::Angle);
  req.turn_rate_radps = sec->quantity("turn_rate", Dim::AngularRate);
  only_for(TrimKind::LevelTurn, "bank_deg", req.bank_rad || req.turn_rate_radps);
  if (req.kind == TrimKind::LevelTurn && req.bank_rad.has_value() == req.turn_rate_radps.has_value())
    sec->fail("bank_deg", "a level turn needs exactly one of bank_deg or turn_rate_degps");
  if (auto n = sec->number("load_factor")) {
    only_for(TrimKind::Pullup, "load_factor", true);
    req.load_factor = *n;
  } else if (req.kind == TrimKind::Pullup) {
    sec->fail("load_factor", "a pull-up needs its load factor");
  }
  if (auto b = sec->quantity("beta", Dim::Angle)) {
    only_for(TrimKind::SteadySideslip, "beta_deg", true);
    req.beta_rad = *b;
  } else if (req.kind == TrimKind::SteadySideslip) {
    sec->fail("beta_deg", "a steady sideslip needs its sideslip angle");
  }
  if (auto axes = sec->string("axes")) {
    if (*axes == "longitudinal") req.longitudinal_only = true;
    else if (*axes != "all") sec->fail("axes", "expected \"all\" (the default) or \"longitudinal\", got '" + *axes + "'");
    if (req.longitudinal_only && req.kind != TrimKind::StraightLevel && req.kind != TrimKind::Climb &&
        req.kind != TrimKind::Pullup)
      sec->fail("axes", "a longitudinal-only trim is for straight_level, climb or pullup");
  }
  if (auto fixed = sec->strings("fixed")) {
    for (const std::string& name : *fixed) {
      const auto c = control_from_name(name);
      if (!c || !(*c == Control::Throttle || *c == Control::Elevator || *c == Control::Aileron || *c == Control::Rudder))
        sec->fail("fixed", "unknown trim control '" + name + "'; expected throttle_frac, elevator_rad, aileron_rad or rudder_rad");
      req.fixed.push_back(*c);
    }
  }
  sec->reject_unknown();
  return req;
}

std::pair<Scenario, std::optional<TrimRequest>> load_scenario_with_trim(const std::string& path) {
  toml::table table = parse_toml_file(path);
  std::optional<TrimRequest> req;
  if (table.contains("trim")) {
    TomlSection root(table, path, "");
    req = parse_trim_section(root);
    table.erase("trim");
  }
  Scenario s = compile_scenario(table, path, std::filesystem::path(path).parent_path().string());
  return {std::move(s), std::move(req)};
}

}  // namespace fdmkit

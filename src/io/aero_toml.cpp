// [aero]: the aerodynamic model of a native aircraft file (docs/aircraft-format.md): stability
// derivatives, gridded tables, the stall blend (flap, hysteresis), the drag polar, ground effect.
#include "aero_toml.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "aircraft_dimensional.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit {
namespace {

struct VarName {
  std::string_view name;
  AeroVar var;
  Dim dim;  // Angle: accepts _rad/_deg; None: dimensionless
};

// Variables of derivative keys (CL_alpha_per_rad) and of table inputs (alpha_deg).
const std::vector<VarName> kVars = {
    {"alpha", AeroVar::Alpha, Dim::Angle},      {"beta", AeroVar::Beta, Dim::Angle},
    {"absbeta", AeroVar::AbsBeta, Dim::Angle},  {"elevator", AeroVar::Elevator, Dim::Angle},
    {"aileron", AeroVar::Aileron, Dim::Angle},  {"rudder", AeroVar::Rudder, Dim::Angle},
    {"flap", AeroVar::Flap, Dim::Angle},        {"p", AeroVar::PHat, Dim::Angle},
    {"q", AeroVar::QHat, Dim::Angle},           {"r", AeroVar::RHat, Dim::Angle},
    {"alphadot", AeroVar::AlphaDotHat, Dim::Angle},
    {"mach", AeroVar::Mach, Dim::None},         {"speedbrake", AeroVar::Speedbrake, Dim::None},
    {"gear", AeroVar::Gear, Dim::None},
};

// Table inputs and multipliers by boundary name: alpha_deg, mach, alt_msl_m, q_hat ...
struct InputName {
  std::string name;
  AeroVar var;
  double si_to_name;  // multiply the SI value by this to get the named unit
};
std::vector<InputName> input_names() {
  std::vector<InputName> v;
  for (const auto& n : kVars) {
    const bool rate = n.var == AeroVar::PHat || n.var == AeroVar::QHat || n.var == AeroVar::RHat ||
                      n.var == AeroVar::AlphaDotHat;
    if (rate) {
      v.push_back({std::string(n.name) + "_hat", n.var, 1.0});
    } else if (n.dim == Dim::Angle) {
      v.push_back({std::string(n.name) + "_rad", n.var, 1.0});
      v.push_back({std::string(n.name) + "_deg", n.var, units::kRadToDeg});
    } else {
      v.push_back({std::string(n.name) + (n.var == AeroVar::Mach ? "" : "_frac"), n.var, 1.0});
    }
  }
  v.push_back({"alt_msl_m", AeroVar::AltMsl, 1.0});
  v.push_back({"alt_msl_ft", AeroVar::AltMsl, 1.0 / units::kFtToM});
  return v;
}

std::optional<Coef> coef_from_name(std::string_view s) {
  static const std::map<std::string_view, Coef> m{{"CL", Coef::CL}, {"CD", Coef::CD}, {"CY", Coef::CY},
                                                  {"CX", Coef::CX}, {"CZ", Coef::CZ}, {"Cl", Coef::Cl},
                                                  {"Cm", Coef::Cm}, {"Cn", Coef::Cn}};
  auto it = m.find(s);
  if (it == m.end()) return std::nullopt;
  return it->second;
}

// CL0, CL_alpha_per_rad, CD_beta2_per_rad2, CD_gear_per_frac ...
void parse_derivatives(TomlSection& sec, AeroModel& aero) {
  const std::string expected =
      "expected <coefficient>0 or <coefficient>_<variable>_per_<unit>, coefficient one of CL CD CY "
      "CX CZ Cl Cm Cn, variable one of alpha beta absbeta elevator aileron rudder flap p q r "
      "alphadot mach speedbrake gear (alpha2/beta2 for squares), unit rad, deg, rad2, deg2 or frac";
  for (const std::string& key : sec.keys()) {
    AeroTerm term;
    const auto us = key.find('_');
    const std::string coef_name = key.substr(0, us == std::string::npos ? key.size() - 1 : us);
    if (us == std::string::npos) {
      // CL0-style constant.
      if (key.size() < 2 || key.back() != '0') sec.fail(key, expected);
      auto c = coef_from_name(key.substr(0, key.size() - 1));
      if (!c) sec.fail(key, expected);
      term.coef = *c;
      term.scale = sec.require_number(key);
      term.static_lift = (*c == Coef::CL);
      aero.terms.push_back(term);
      continue;
    }
    auto c = coef_from_name(coef_name);
    if (!c) sec.fail(key, expected);
    const std::string rest = key.substr(us + 1);  // alpha_per_rad
    const auto per = rest.find("_per_");
    if (per == std::string::npos) sec.fail(key, expected);
    std::string var = rest.substr(0, per);
    const std::string unit = rest.substr(per + 5);
    bool squared = false;
    if (var.size() > 1 && var.back() == '2') {
      squared = true;
      var.pop_back();
    }
    const auto vit = std::find_if(kVars.begin(), kVars.end(), [&](const VarName& v) { return v.name == var; });
    if (vit == kVars.end()) sec.fail(key, "unknown variable '" + var + "'; " + expected);
    double factor = 1.0;
    if (vit->dim == Dim::Angle) {
      const std::string want_rad = squared ? "rad2" : "rad", want_deg = squared ? "deg2" : "deg";
      if (unit == want_rad) factor = 1.0;
      else if (unit == want_deg) factor = squared ? units::kRadToDeg * units::kRadToDeg : units::kRadToDeg;
      else sec.fail(key, "unknown unit 'per_" + unit + "' for '" + var + "'; expected per_" + want_rad + " or per_" + want_deg);
    } else if (!(unit == "frac" || (vit->var == AeroVar::Mach && unit == "mach"))) {
      sec.fail(key, "unknown unit 'per_" + unit + "' for '" + var + "'; expected per_" + (vit->var == AeroVar::Mach ? "mach" : "frac"));
    }
    term.coef = *c;
    term.scale = sec.require_number(key) * factor;
    term.multiply_by = vit->var;
    if (squared) term.multiply_by2 = vit->var;
    // The attached lift curve (what the stall blends and ground effect scales): CL0 and CL_alpha.
    // A CL_flap term adds outside it (kept past the stall, so CLmax rises by exactly its value).
    term.static_lift = (*c == Coef::CL && vit->var == AeroVar::Alpha && !squared);
    if (vit->var == AeroVar::AlphaDotHat) aero.uses_alpha_dot = true;
    aero.terms.push_back(term);
  }
}

// `which` names the table in its errors ("[[aero.table]] 2 of 4"); it gains the coefficient and
// the inputs as soon as they are read.
void parse_table_body(TomlSection& sec, AeroModel& aero, std::string& which) {
  static const std::vector<InputName> names = input_names();
  AeroTerm term;
  const std::string cname = sec.require_string("coefficient");
  auto c = coef_from_name(cname);
  if (!c) sec.fail("coefficient", "unknown coefficient '" + cname + "'; expected one of CL CD CY CX CZ Cl Cm Cn");
  term.coef = *c;
  which += ": " + cname;
  auto inputs = sec.strings("inputs");
  if (!inputs || inputs->empty() || inputs->size() > Table::kMaxDims)
    sec.fail("inputs", "expected 1 to 4 input names, e.g. inputs = [\"alpha_deg\", \"mach\"]");
  for (std::size_t d = 0; d < inputs->size(); ++d) which += (d == 0 ? " over " : ", ") + (*inputs)[d];
  std::vector<std::vector<double>> bps;
  std::size_t expected_size = 1;
  for (std::size_t d = 0; d < inputs->size(); ++d) {
    const std::string& in = (*inputs)[d];
    auto it = std::find_if(names.begin(), names.end(), [&](const InputName& n) { return n.name == in; });
    if (it == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : " ") + n.name;
      sec.fail("inputs", "unknown input '" + in + "'; expected one of: " + known);
    }
    term.inputs[d] = it->var;
    term.input_scale[d] = it->si_to_name;
    auto bp = sec.numbers(in);
    if (!bp || bp->empty()) sec.fail_missing(in, "missing breakpoints for input '" + in + "' (an array of numbers)");
    for (std::size_t i = 1; i < bp->size(); ++i)
      if (!((*bp)[i] > (*bp)[i - 1]))
        sec.fail(in, "breakpoints must be strictly increasing (element " + std::to_string(i) + ": " +
                         std::to_string((*bp)[i]) + " after " + std::to_string((*bp)[i - 1]) + ")");
    expected_size *= bp->size();
    bps.push_back(*bp);
  }
  // Values: nested arrays matching the breakpoints, flattened row-major.
  const toml::node* vn = sec.raw("values");
  if (!vn) sec.fail_missing("values", "missing table values");
  std::vector<double> flat;
  std::vector<std::size_t> at;  // the index of the element being read, one per input
  const auto element = [&] {
    std::string e = "values";
    for (std::size_t i : at) e += "[" + std::to_string(i) + "]";
    return e;
  };
  std::function<void(const toml::node&, std::size_t)> walk = [&](const toml::node& n, std::size_t depth) {
    if (depth == bps.size()) {
      std::optional<double> v;
      if (n.is_floating_point()) v = n.as_floating_point()->get();
      else if (n.is_integer()) v = static_cast<double>(n.as_integer()->get());
      if (!v) sec.fail("values", "expected numbers at depth " + std::to_string(depth));
      if (!std::isfinite(*v))
        sec.fail_at(static_cast<int>(n.source().begin.line), "values",
                    "expected finite numbers, got " + std::string(std::isnan(*v) ? "nan" : "inf") + " at " + element());
      flat.push_back(*v);
      return;
    }
    if (!n.is_array())
      sec.fail("values", "expected nested arrays of depth " + std::to_string(bps.size()) + " (one level per input)");
    const auto& arr = *n.as_array();
    if (arr.size() != bps[depth].size())
      sec.fail("values", "wrong table size: dimension " + std::to_string(depth + 1) + " ('" + (*inputs)[depth] +
                             "') has " + std::to_string(bps[depth].size()) + " breakpoints but " +
                             std::to_string(arr.size()) + " values");
    at.push_back(0);
    for (const auto& el : arr) {
      walk(el, depth + 1);
      ++at.back();
    }
    at.pop_back();
  };
  walk(*vn, 0);
  if (flat.size() != expected_size) sec.fail("values", "wrong table size");
  if (auto m = sec.string("multiply_by")) {
    auto it = std::find_if(names.begin(), names.end(), [&](const InputName& n) { return n.name == *m; });
    if (it == names.end()) sec.fail("multiply_by", "unknown variable '" + *m + "'");
    term.multiply_by = it->var;
    term.scale = it->si_to_name;  // the table is per named unit
    if (it->var == AeroVar::AlphaDotHat) aero.uses_alpha_dot = true;
  }
  sec.string("description");
  // A CL table of alpha, flap, Mach and altitude only (no multiplier) is part of the attached lift curve.
  if (term.coef == Coef::CL && term.multiply_by == AeroVar::One) {
    term.static_lift = true;
    for (std::size_t d = 0; d < inputs->size(); ++d) {
      const AeroVar v = term.inputs[d];
      if (!(v == AeroVar::Alpha || v == AeroVar::Flap || v == AeroVar::Mach || v == AeroVar::AltMsl))
        term.static_lift = false;
    }
  }
  term.table = static_cast<int>(aero.tables.size());
  aero.tables.emplace_back(std::move(bps), std::move(flat));
  aero.terms.push_back(term);
  sec.reject_unknown();
}

// A file may hold many [[aero.table]]: every error of one says which (its place, coefficient and
// inputs), since they share the keys aero.table.values, aero.table.alpha_deg ...
void parse_table(TomlSection& sec, AeroModel& aero, std::size_t index, std::size_t count) {
  std::string which = "[[aero.table]] " + std::to_string(index + 1) + " of " + std::to_string(count);
  try {
    parse_table_body(sec, aero, which);
  } catch (const ModelError& e) {
    throw ModelError(e.file(), e.line(), e.key(), e.expected() + " (in " + which + ")");
  }
}

// An array of angles given as <base>_deg or <base>_rad, in rad.
std::optional<std::vector<double>> angle_array(TomlSection& sec, const std::string& base, std::string* key_out) {
  for (const auto& u : units_for(Dim::Angle)) {
    const std::string key = base + "_" + std::string(u.suffix);
    if (auto v = sec.numbers(key)) {
      for (double& x : *v) x *= u.to_si;
      if (key_out) *key_out = key;
      return v;
    }
  }
  return std::nullopt;
}

void require_increasing(TomlSection& sec, const std::string& key, const std::vector<double>& bp) {
  if (bp.empty()) sec.fail(key, "expected at least one breakpoint");
  for (std::size_t i = 1; i < bp.size(); ++i)
    if (!(bp[i] > bp[i - 1]))
      sec.fail(key, "breakpoints must be strictly increasing (element " + std::to_string(i) + ")");
}

// A 1-D table appended to the model's tables; returns its index.
int add_table(AeroModel& aero, std::vector<double> bp, std::vector<double> values) {
  aero.tables.emplace_back(std::vector<std::vector<double>>{std::move(bp)}, std::move(values));
  return static_cast<int>(aero.tables.size()) - 1;
}

void parse_stall(TomlSection& st, AeroModel& am) {
  auto& s = am.stall;
  s.enabled = true;
  s.rate = st.require_number("blend_rate_per_rad");
  if (!(s.rate > 0.0)) st.fail("blend_rate_per_rad", "expected a rate > 0");
  std::string flap_key, a0_key;
  const auto flaps = angle_array(st, "flap_breakpoints", &flap_key);
  const auto a0s = angle_array(st, "alpha0_by_flap", &a0_key);
  if (flaps || a0s) {
    if (!flaps) st.fail(a0_key, "needs flap_breakpoints_deg = [...] (the flap angles of alpha0_by_flap)");
    if (!a0s) st.fail(flap_key, "needs alpha0_by_flap_deg = [...] (alpha0 at each flap breakpoint)");
    require_increasing(st, flap_key, *flaps);
    if (a0s->size() != flaps->size())
      st.fail(a0_key, "expected " + std::to_string(flaps->size()) + " values, one per flap breakpoint, got " +
                          std::to_string(a0s->size()));
    if (st.quantity("alpha0", Dim::Angle))  // (has_quantity would also see alpha0_by_flap_*)
      st.fail(st.quantity_key("alpha0", Dim::Angle), "give alpha0 or alpha0_by_flap, not both");
    for (double a : *a0s)
      if (!(a > 0.0)) st.fail(a0_key, "expected stall angles > 0");
    s.alpha0 = (*a0s)[0];
    s.alpha0_flap_table = add_table(am, *flaps, *a0s);
  } else {
    s.alpha0 = st.require_quantity("alpha0", Dim::Angle);
    if (!(s.alpha0 > 0.0)) st.fail(st.quantity_key("alpha0", Dim::Angle), "expected a stall angle > 0");
  }
  if (auto h = st.quantity("hysteresis", Dim::Angle)) {
    const std::string key = st.quantity_key("hysteresis", Dim::Angle);
    double a0_min = s.alpha0;
    if (a0s) a0_min = *std::min_element(a0s->begin(), a0s->end());
    if (!(*h > 0.0 && *h < a0_min))
      st.fail(key, "expected a hysteresis band > 0 and below the stall angle alpha0 (the reattachment angle "
                   "alpha0 - hysteresis must stay > 0)");
    s.hysteresis = *h;
    if (auto tau = st.quantity("hysteresis_time_constant", Dim::Time)) {
      if (!(*tau > 0.0))
        st.fail(st.quantity_key("hysteresis_time_constant", Dim::Time), "expected a time constant > 0");
      s.hysteresis_time_constant = *tau;
    }
  } else if (st.has_quantity("hysteresis_time_constant")) {
    st.fail(st.quantity_key("hysteresis_time_constant", Dim::Time), "only with a hysteresis band (hysteresis_deg)");
  }
  st.reject_unknown();
}

void parse_polar(TomlSection& pol, const ReferenceGeometry& rg, AeroModel& am) {
  am.polar.enabled = true;
  if (auto e = pol.number("oswald_efficiency")) {
    if (!(*e > 0.0 && *e <= 1.0)) pol.fail("oswald_efficiency", "expected 0 < e <= 1");
    if (!(rg.span > 0.0)) pol.fail("oswald_efficiency", "needs a span > 0 for the aspect ratio");
    const double AR = rg.span * rg.span / rg.area;
    am.polar.k = 1.0 / (units::kPi * *e * AR);
  } else if (auto k = pol.number("k_induced")) {
    am.polar.k = *k;
  } else {
    pol.fail_missing("oswald_efficiency", "missing: give oswald_efficiency or k_induced");
  }
  am.polar.cl_min_drag = pol.number("cl_min_drag").value_or(0.0);
  pol.reject_unknown();
}

void parse_ground_effect(TomlSection& g, const ReferenceGeometry& rg, AeroModel& am) {
  auto& ge = am.ground_effect;
  ge.enabled = true;
  if (!(rg.span > 0.0)) g.fail("", "ground effect needs reference.span_m > 0 (it depends on height / span)");
  const Vec3 wing = g.vec3_quantity("wing_position", Dim::Length).value_or(rg.aero_reference_point_B);
  ge.wing_B = {wing.x(), wing.y(), wing.z()};
  const auto hb = g.numbers("height_over_span");
  const auto table = [&](const char* key) -> int {
    auto v = g.numbers(key);
    if (!v) return -1;
    if (!hb) g.fail(key, "needs height_over_span = [...] (its breakpoints)");
    if (v->size() != hb->size())
      g.fail(key, "expected " + std::to_string(hb->size()) + " values, one per height_over_span breakpoint, got " +
                      std::to_string(v->size()));
    for (double f : *v)
      if (!(f > 0.0)) g.fail(key, "expected factors > 0");
    return add_table(am, *hb, *v);
  };
  if (hb) {
    require_increasing(g, "height_over_span", *hb);
    if ((*hb)[0] < 0.0) g.fail("height_over_span", "expected heights over span >= 0");
  }
  ge.lift_table = table("lift_factor");
  ge.drag_table = table("induced_drag_factor");
  if (hb && ge.lift_table < 0 && ge.drag_table < 0)
    g.fail("height_over_span", "breakpoints without lift_factor or induced_drag_factor");
  if (ge.lift_table < 0) {
    // Closed form: needs the polar's k and the lift-curve slope.
    if (!am.polar.enabled)
      g.fail("lift_factor", "the closed-form lift factor needs [aero.polar] (k = 1 / (pi e AR)); or give "
                            "lift_factor = [...] over height_over_span");
    double a = 0.0;
    if (auto given = g.number("lift_curve_slope_per_rad")) {
      a = *given;
    } else {
      for (const AeroTerm& t : am.terms)
        if (t.coef == Coef::CL && t.table < 0 && t.multiply_by == AeroVar::Alpha && t.multiply_by2 == AeroVar::One)
          a += t.scale;
    }
    if (!(a > 0.0))
      g.fail("lift_curve_slope_per_rad", "the closed-form lift factor needs a lift-curve slope > 0 (CL_alpha_per_rad "
                                         "in [aero.derivatives], or lift_curve_slope_per_rad here)");
    ge.k_cl_alpha = am.polar.k * a;
    if (!(ge.k_cl_alpha < 1.0))
      g.fail("lift_curve_slope_per_rad", "k CL_alpha = " + std::to_string(ge.k_cl_alpha) +
                                         " must be < 1 (the induced angle cannot exceed the angle of attack)");
  } else if (g.has("lift_curve_slope_per_rad")) {
    g.fail("lift_curve_slope_per_rad", "only for the closed-form lift factor (not with a lift_factor table)");
  }
  g.string("description");
  g.reject_unknown();
}

}  // namespace

void parse_aero(TomlSection& aero, const MassProperties& mass, const ReferenceGeometry& rg, AeroModel& am) {
  if (auto axes = aero.string("moment_axes")) {
    if (*axes == "stability") am.moments_in_stability_axes = true;
    else if (*axes != "body") aero.fail("moment_axes", "expected \"body\" or \"stability\"");
  }
  if (auto der = aero.section("derivatives")) parse_derivatives(*der, am);
  if (auto dim = aero.section("dimensional")) parse_dimensional_derivatives(*dim, mass, rg, am);
  auto tables = aero.sections("table");
  for (std::size_t i = 0; i < tables.size(); ++i) parse_table(tables[i], am, i, tables.size());
  if (auto st = aero.section("stall")) parse_stall(*st, am);
  if (auto pol = aero.section("polar")) parse_polar(*pol, rg, am);
  if (auto ge = aero.section("ground_effect")) parse_ground_effect(*ge, rg, am);
  aero.string("drag_form_note");
  aero.reject_unknown();
}

}  // namespace fdmkit

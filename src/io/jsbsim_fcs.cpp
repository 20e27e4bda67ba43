// JSBSim flight-control components into fdmkit's FCS library. Element names and defaults follow
// JSBSim's FGFCSComponent, FGGain, FGSummer, FGSwitch, FGCondition, FGPID, FGFilter, FGKinematic,
// FGDeadBand, FGFCSFunction, FGActuator, FGSensor, FGAngles, FGDistributor, FGWaypoint and
// FGLinearActuator; docs/fcs.md says what each kind computes.
#include "jsbsim_fcs.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "fdmkit/dynamics/fcs_run.hpp"
#include "jsbsim_xml.hpp"

namespace fdmkit {
namespace {

using Op = DaveProgram::Op;
constexpr double kDeg = M_PI / 180.0;

bool parse_number(const std::string& t, double& v) {
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return *end == '\0';
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

bool is_component(const std::string& k) {
  static const char* kinds[] = {"pure_gain", "scheduled_gain", "aerosurface_scale", "summer", "switch", "pid",
                                "integrator", "lag_filter", "lead_lag_filter", "washout_filter",
                                "second_order_filter", "kinematic", "deadband", "fcs_function", "actuator",
                                "sensor", "angle", "distributor", "waypoint_heading", "waypoint_distance",
                                "accelerometer", "gyro", "magnetometer", "linear_actuator"};
  for (const char* s : kinds)
    if (k == s) return true;
  return false;
}

// Elements every component may hold (FGFCSComponent) besides its own.
bool is_common(const std::string& k) {
  return k == "input" || k == "output" || k == "clipto" || k == "delay" || k == "description" || k == "documentation";
}

}  // namespace

std::string jsbsim_component_output(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  std::string p = name;  // FGPropertyManager::mkPropertyName(name, lowercase = true)
  for (char& ch : p) {
    if (std::isupper(static_cast<unsigned char>(ch))) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    else if (std::isspace(static_cast<unsigned char>(ch))) ch = '-';
  }
  return "fcs/" + p;
}

void JsbFcsBuilder::fail(const JsbFile& f, const pugi::xml_node& n, const std::string& what) const { jsb_fail(f, n, what); }

void JsbFcsBuilder::declare(const std::vector<JsbFcsChannel>& channels) {
  for (const JsbFcsChannel& ch : channels)
    for (pugi::xml_node c : ch.node.children()) {
      if (c.type() != pugi::node_element || !is_component(c.name())) continue;
      const std::string name = c.attribute("name").value();
      if (name.empty()) fail(*ch.f, c, "a flight-control component needs a name");
      const std::string out = jsbsim_component_output(name);
      if (std::string(c.name()) != "distributor") tape_.write(out);
      for (pugi::xml_node o : c.children("output")) tape_.write(jsb_text(o));
      if (std::string(c.name()) == "actuator") {
        for (const char* p : {"/malfunction/fail_zero", "/malfunction/fail_hardover", "/malfunction/fail_stuck"})
          tape_.declare(out + p, 0.0);
        tape_.write(out + "/saturated");
      }
      if (std::string(c.name()) == "sensor") {
        for (const char* p : {"/malfunction/fail_low", "/malfunction/fail_high", "/malfunction/fail_stuck"})
          tape_.declare(out + p, 0.0);
        if (pugi::xml_node q = c.child("quantization"); q && q.attribute("name")) tape_.write(q.attribute("name").value());
      }
      if (std::string(c.name()) == "distributor")
        for (pugi::xml_node cs : c.children("case"))
          for (pugi::xml_node p : cs.children("property")) tape_.write(jsb_text(p));
    }
}

FcsInput JsbFcsBuilder::input(const JsbFile& f, const pugi::xml_node& n, const std::string& text) {
  if (text.empty()) fail(f, n, "expected a property or a number");
  double v = 0.0;
  if (parse_number(text, v)) return {tape_.constant(v), false};
  if (text.front() == '-') return {tape_.read(text.substr(1), f, n), true};
  return {tape_.read(text, f, n), false};
}

// A "number or property" parameter (FGParameterValue): a constant slot, a property's slot, or for
// "-prop" a slot the component's preamble fills with the negation each frame.
int JsbFcsBuilder::param(const JsbFile& f, const pugi::xml_node& n) {
  const FcsInput in = input(f, n, jsb_text(n));
  if (!in.negate) return in.slot;
  if (negated_.size() <= static_cast<std::size_t>(in.slot)) negated_.resize(static_cast<std::size_t>(in.slot) + 1, -1);
  int& neg = negated_[static_cast<std::size_t>(in.slot)];
  if (neg < 0) neg = tape_.temp();
  pending_negations_.push_back({in.slot, neg});
  return neg;
}

int JsbFcsBuilder::param_child(const JsbFile& f, const pugi::xml_node& n, const char* child, double fallback) {
  const pugi::xml_node c = n.child(child);
  return c ? param(f, c) : tape_.constant(fallback);
}

int JsbFcsBuilder::condition(const JsbFile& f, const pugi::xml_node& n, FcsComponent& c) {
  FcsCondition g;
  g.group = true;
  const std::string logic = n.attribute("logic").value();
  if (!logic.empty() && logic != "AND" && logic != "OR") fail(f, n, "logic must be AND or OR, got '" + logic + "'");
  g.logic_or = logic == "OR";
  const int at = static_cast<int>(c.conditions.size());
  c.conditions.push_back(g);
  std::istringstream lines(n.child_value());
  for (std::string line; std::getline(lines, line);) {
    std::istringstream w(line);
    std::string a, op, b, extra;
    if (!(w >> a)) continue;
    if (!(w >> op >> b) || (w >> extra)) fail(f, n, "a condition is 'property operator value', got '" + line + "'");
    static const std::pair<const char*, FcsCompare> ops[] = {
        {"==", FcsCompare::Eq}, {"!=", FcsCompare::Ne}, {">", FcsCompare::Gt}, {">=", FcsCompare::Ge},
        {"<", FcsCompare::Lt},  {"<=", FcsCompare::Le}, {"EQ", FcsCompare::Eq}, {"NE", FcsCompare::Ne},
        {"GT", FcsCompare::Gt}, {"GE", FcsCompare::Ge}, {"LT", FcsCompare::Lt}, {"LE", FcsCompare::Le}};
    FcsCondition leaf;
    bool found = false;
    for (const auto& [name, cmp] : ops)
      if (upper(op) == name) { leaf.cmp = cmp; found = true; }
    if (!found) fail(f, n, "unknown comparison '" + op + "' (==, !=, >, >=, <, <=, eq, ne, gt, ge, lt, le)");
    leaf.a = tape_.read(a, f, n);
    double v = 0.0;
    leaf.b = parse_number(b, v) ? tape_.constant(v) : tape_.read(b, f, n);
    c.conditions[static_cast<std::size_t>(at)].children.push_back(static_cast<int>(c.conditions.size()));
    c.conditions.push_back(leaf);
  }
  for (pugi::xml_node k : n.children()) {
    if (k.type() != pugi::node_element) continue;
    if (std::string(k.name()) != n.name()) fail(f, k, std::string("a nested condition must be a <") + n.name() + ">");
    const int child = condition(f, k, c);
    c.conditions[static_cast<std::size_t>(at)].children.push_back(child);
  }
  return at;
}

void JsbFcsBuilder::build(const std::vector<JsbFcsChannel>& channels, double dt) {
  for (const JsbFcsChannel& ch : channels) {
    FcsChannel fc;
    fc.name = ch.node.attribute("name").value();
    fc.exec_rate = ch.node.attribute("execrate").as_int(1);
    if (fc.exec_rate < 1) fail(*ch.f, ch.node, "execrate must be at least 1");
    if (pugi::xml_attribute e = ch.node.attribute("execute")) fc.enable = tape_.read(e.value(), *ch.f, ch.node);
    fc.first = static_cast<int>(sys_.components.size());
    for (pugi::xml_node c : ch.node.children()) {
      if (c.type() != pugi::node_element) continue;
      const std::string k = c.name();
      if (k == "documentation" || k == "description") continue;
      if (!is_component(k)) fail(*ch.f, c, "unknown flight-control component <" + k + ">");
      component(*ch.f, c, dt * fc.exec_rate);
    }
    fc.count = static_cast<int>(sys_.components.size()) - fc.first;
    sys_.channels.push_back(fc);
  }
}

void JsbFcsBuilder::component(const JsbFile& f, const pugi::xml_node& n, double channel_dt) {
  const std::string k = n.name();
  FcsComponent c;
  c.name = n.attribute("name").value();
  const std::string out = jsbsim_component_output(c.name);
  pending_negations_.clear();
  auto number = [&](const char* child, double fallback) {
    const pugi::xml_node e = n.child(child);
    if (!e) return fallback;
    double v = 0.0;
    if (!parse_number(jsb_text(e), v)) fail(f, e, std::string("<") + child + "> must be a number, got '" + jsb_text(e) + "'");
    return v;
  };
  std::vector<std::string> own;  // the elements this kind reads, besides the common ones
  auto reads = [&](std::initializer_list<const char*> names) { own.insert(own.end(), names.begin(), names.end()); };

  for (pugi::xml_node i : n.children("input")) c.inputs.push_back(input(f, i, jsb_text(i)));
  if (k != "distributor") c.output = tape_.write(out);
  for (pugi::xml_node o : n.children("output")) c.extra_outputs.push_back(tape_.write(jsb_text(o)));
  if (pugi::xml_node clip = n.child("clipto")) {
    if (!clip.child("min") || !clip.child("max")) fail(f, clip, "<clipto> needs <min> and <max>");
    c.clip_min = param(f, clip.child("min"));
    c.clip_max = param(f, clip.child("max"));
    const std::string type = clip.attribute("type").value();
    if (!type.empty() && type != "cyclic") fail(f, clip, "clipto type must be cyclic, got '" + type + "'");
    c.clip_cyclic = type == "cyclic";
  }
  if (pugi::xml_node d = n.child("delay")) {
    double v = 0.0;
    if (!parse_number(jsb_text(d), v) || v < 0.0) fail(f, d, "a delay is a non-negative number");
    const std::string type = d.attribute("type").value();
    if (type == "time") c.delay_frames = static_cast<int>(v / channel_dt);  // JSBSim truncates
    else if (type.empty() || type == "frames") c.delay_frames = static_cast<int>(v);
    else fail(f, d, "delay type must be time or frames, got '" + type + "'");
  }
  const bool needs_input = k != "switch" && k != "distributor" && k != "angle" && k != "fcs_function" &&
                           k != "waypoint_heading" && k != "waypoint_distance" && k != "kinematic" &&
                           k != "accelerometer" && k != "gyro" && k != "magnetometer";
  if (needs_input && c.inputs.empty()) fail(f, n, "<" + k + "> '" + c.name + "' needs an <input>");
  if (k == "kinematic" && c.inputs.empty()) fail(f, n, "<kinematic> '" + c.name + "' needs an <input>");

  auto unit_of = [&](const pugi::xml_node& e, const char* deflt) {
    std::string u = upper(e.attribute("unit").value());
    if (u.empty()) u = deflt;
    if (u != "RAD" && u != "DEG") fail(f, e, "unit must be RAD or DEG, got '" + u + "'");
    return u == "DEG" ? kDeg : 1.0;
  };
  auto required = [&](const char* child) {
    const pugi::xml_node e = n.child(child);
    if (!e) fail(f, n, "<" + k + "> '" + c.name + "' needs a <" + child + ">");
    return e;
  };

  if (k == "pure_gain" || k == "scheduled_gain" || k == "aerosurface_scale") {
    reads({"gain"});
    c.gain = param_child(f, n, "gain", 1.0);
    if (k == "pure_gain") {
      c.kind = FcsKind::Gain;
    } else if (k == "aerosurface_scale") {
      reads({"domain", "range", "zero_centered"});
      c.kind = FcsKind::AerosurfaceScale;
      auto bounds = [&](const char* which, double& lo, double& hi) {
        if (pugi::xml_node e = n.child(which)) {
          for (const char* b : {"min", "max"})
            if (pugi::xml_node v = e.child(b); v) {
              double x = 0.0;
              if (!parse_number(jsb_text(v), x)) fail(f, v, "expected a number");
              (std::string(b) == "min" ? lo : hi) = x;
            }
        }
      };
      bounds("domain", c.domain_min, c.domain_max);
      bounds("range", c.range_min, c.range_max);
      if (pugi::xml_node z = n.child("zero_centered")) {
        const std::string t = jsb_text(z);
        c.zero_centered = !(t == "0" || t == "false" || t == "FALSE");
      }
    } else {
      // The schedule is compiled onto the tape (it may read any property), and the component is a
      // Function of it: out = gain * table * input.
      reads({"table"});
      c.kind = FcsKind::Function;
      const pugi::xml_node t = required("table");
      c.tape_begin = tape_.here();
      const int tv = tape_.table(f, t);
      c.result = tape_.emit(Op::Mul, tape_.temp(), tv, c.gain);
      c.tape_end = tape_.here();
      c.gain = -1;
    }
  } else if (k == "summer") {
    reads({"bias"});
    c.kind = FcsKind::Summer;
    c.bias = number("bias", 0.0);
  } else if (k == "switch") {
    reads({"default", "test"});
    c.kind = FcsKind::Switch;
    if (pugi::xml_node d = n.child("default")) c.default_value = input(f, d, d.attribute("value").value());
    for (pugi::xml_node t : n.children("test")) {
      FcsSwitchTest st;
      if (!t.attribute("value")) fail(f, t, "a switch test needs a value");
      st.value = input(f, t, t.attribute("value").value());
      st.condition = condition(f, t, c);
      c.tests.push_back(st);
    }
  } else if (k == "pid") {
    reads({"kp", "ki", "kd", "trigger", "pvdot"});
    c.kind = FcsKind::Pid;
    c.kp = param_child(f, n, "kp", 0.0);
    c.ki = param_child(f, n, "ki", 0.0);
    c.kd = param_child(f, n, "kd", 0.0);
    c.pid_standard = std::string(n.attribute("type").value()) == "standard";
    c.integration = FcsIntegration::AB2;  // FGPID: anything but rect, trap, ab3 is ab2
    if (pugi::xml_node ki = n.child("ki")) {
      const std::string t = ki.attribute("type").value();
      if (t == "rect") c.integration = FcsIntegration::Rect;
      else if (t == "trap") c.integration = FcsIntegration::Trap;
      else if (t == "ab3") c.integration = FcsIntegration::AB3;
    }
    if (pugi::xml_node tr = n.child("trigger")) c.trigger = tape_.read(jsb_text(tr), f, tr);
    if (pugi::xml_node pv = n.child("pvdot")) c.pvdot = tape_.read(jsb_text(pv), f, pv);
  } else if (k == "integrator") {
    reads({"c1", "trigger"});
    c.kind = FcsKind::Integrator;
    c.ki = param_child(f, n, "c1", 0.0);
    c.integration = FcsIntegration::Trap;  // FGFilter's integrator: trapezoidal
    if (pugi::xml_node tr = n.child("trigger")) c.trigger = tape_.read(jsb_text(tr), f, tr);
  } else if (k == "lag_filter" || k == "washout_filter" || k == "lead_lag_filter" || k == "second_order_filter") {
    reads({"c1", "c2", "c3", "c4", "c5", "c6", "trigger"});
    c.kind = k == "lag_filter" ? FcsKind::Lag : k == "washout_filter" ? FcsKind::Washout
           : k == "lead_lag_filter" ? FcsKind::LeadLag : FcsKind::SecondOrder;
    const int count = c.kind == FcsKind::Lag || c.kind == FcsKind::Washout ? 1 : c.kind == FcsKind::LeadLag ? 4 : 6;
    for (int j = 0; j < count; ++j) {
      const std::string cj = "c" + std::to_string(j + 1);
      c.c[static_cast<std::size_t>(j)] = param_child(f, n, cj.c_str(), 0.0);
    }
    if (n.child("trigger")) unsupported_(f, n.child("trigger"), "a filter's trigger (JSBSim: integrator only) is not supported");
  } else if (k == "kinematic") {
    reads({"traverse", "noscale"});
    c.kind = FcsKind::Kinematic;
    for (pugi::xml_node s : required("traverse").children("setting")) {
      double p = 0.0, t = 0.0;
      if (!s.child("position") || !parse_number(jsb_text(s.child("position")), p)) fail(f, s, "a setting needs a numeric <position>");
      if (!s.child("time") || !parse_number(jsb_text(s.child("time")), t)) fail(f, s, "a setting needs a numeric <time>");
      if (!c.detents.empty() && !(p > c.detents.back())) fail(f, s, "detent positions must increase");
      c.detents.push_back(p);
      c.transition_times_s.push_back(t);
    }
    if (c.detents.size() < 2) fail(f, n, "a kinematic needs at least two <setting>s");
    c.kinematic_scale = !n.child("noscale");
  } else if (k == "deadband") {
    reads({"width", "gain"});
    c.kind = FcsKind::Deadband;
    c.width = param_child(f, n, "width", 0.0);
    c.gain_value = number("gain", 1.0);
  } else if (k == "fcs_function") {
    reads({"function"});
    c.kind = FcsKind::Function;
    const pugi::xml_node fn = required("function");
    c.tape_begin = tape_.here();
    c.result = tape_.temp();
    tape_.function(f, fn, c.result);
    c.tape_end = tape_.here();
  } else if (k == "actuator") {
    reads({"lag", "rate_limit", "bias", "deadband_width", "hysteresis_width"});
    c.kind = FcsKind::Actuator;
    if (pugi::xml_node l = n.child("lag")) c.lag = param(f, l);
    for (pugi::xml_node r : n.children("rate_limit")) {
      const std::string sense = r.attribute("sense").value();
      const int slot = param(f, r);
      if (sense.empty()) c.rate_limit_incr = c.rate_limit_decr = slot;
      else if (sense.rfind("incr", 0) == 0) c.rate_limit_incr = slot;
      else if (sense.rfind("decr", 0) == 0) c.rate_limit_decr = slot;
      else fail(f, r, "rate_limit sense must be incr or decr, got '" + sense + "'");
    }
    c.bias = number("bias", 0.0);
    c.deadband_width = number("deadband_width", 0.0);
    c.hysteresis_width = number("hysteresis_width", 0.0);
    c.fail_zero = tape_.find(out + "/malfunction/fail_zero");
    c.fail_hardover = tape_.find(out + "/malfunction/fail_hardover");
    c.fail_stuck = tape_.find(out + "/malfunction/fail_stuck");
    c.saturated_output = tape_.write(out + "/saturated");
  } else if (k == "sensor") {
    reads({"lag", "noise", "drift_rate", "gain", "bias", "quantization"});
    c.kind = FcsKind::Sensor;
    c.sensor_lag = number("lag", 0.0);
    if (pugi::xml_node no = n.child("noise")) {
      c.noise = number("noise", 0.0);
      const std::string var = upper(no.attribute("variation").value());
      if (!var.empty() && var != "PERCENT" && var != "ABSOLUTE") fail(f, no, "noise variation must be PERCENT or ABSOLUTE");
      c.noise_type = var == "ABSOLUTE" ? FcsNoise::Absolute : FcsNoise::Percent;
      const std::string dist = upper(no.attribute("distribution").value());
      if (!dist.empty() && dist != "UNIFORM" && dist != "GAUSSIAN") fail(f, no, "noise distribution must be UNIFORM or GAUSSIAN");
      c.noise_gaussian = dist == "GAUSSIAN";
    }
    c.drift_rate = number("drift_rate", 0.0);
    c.gain_value = number("gain", 0.0);
    c.bias = number("bias", 0.0);
    if (pugi::xml_node q = n.child("quantization")) {
      double b = 0.0, lo = 0.0, hi = 0.0;
      if (!q.child("bits") || !parse_number(jsb_text(q.child("bits")), b) || b < 1 || b > 62 || b != std::floor(b))
        fail(f, q, "quantization needs <bits> (a whole number 1 .. 62)");
      if (!q.child("min") || !parse_number(jsb_text(q.child("min")), lo) || !q.child("max") || !parse_number(jsb_text(q.child("max")), hi) || !(hi > lo))
        fail(f, q, "quantization needs numeric <min> < <max>");
      c.bits = static_cast<int>(b);
      c.quant_min = lo;
      c.quant_max = hi;
      if (q.attribute("name")) c.quantized_output = tape_.write(q.attribute("name").value());
    }
    c.fail_low = tape_.find(out + "/malfunction/fail_low");
    c.fail_high = tape_.find(out + "/malfunction/fail_high");
    c.fail_stuck = tape_.find(out + "/malfunction/fail_stuck");
  } else if (k == "angle") {
    reads({"source_angle", "target_angle"});
    c.kind = FcsKind::Angle;
    const pugi::xml_node s = required("source_angle"), t = required("target_angle");
    c.source = tape_.read(jsb_text(s), f, s);
    c.target = tape_.read(jsb_text(t), f, t);
    c.source_unit = unit_of(s, "RAD");
    c.target_unit = unit_of(t, "RAD");
    c.output_unit = 1.0 / unit_of(n, "RAD");
  } else if (k == "waypoint_heading" || k == "waypoint_distance") {
    reads({"target_latitude", "target_longitude", "source_latitude", "source_longitude", "radius"});
    c.kind = k == "waypoint_heading" ? FcsKind::WaypointHeading : FcsKind::WaypointDistance;
    auto ll = [&](const char* child, int& slot, double& unit) {
      const pugi::xml_node e = required(child);
      slot = tape_.read(jsb_text(e), f, e);
      unit = unit_of(e, "RAD");
    };
    ll("target_latitude", c.target_lat, c.target_unit);
    ll("target_longitude", c.target_lon, c.target_lon_unit);
    ll("source_latitude", c.source_lat, c.source_unit);
    ll("source_longitude", c.source_lon, c.source_lon_unit);
    // FGWaypoint: great circles on a sphere (FGLocation's distance and heading).
    c.spherical = true;
    c.sphere_radius_m = number("radius", 20925646.32) * 0.3048;  // JSBSim's mean Earth radius, ft
    const std::string u = upper(n.attribute("unit").value());
    if (c.kind == FcsKind::WaypointHeading) {
      if (!u.empty() && u != "RAD" && u != "DEG") fail(f, n, "unit must be RAD or DEG, got '" + u + "'");
      c.output_unit = u == "DEG" ? 1.0 / kDeg : 1.0;
    } else {
      if (!u.empty() && u != "FT" && u != "M") fail(f, n, "unit must be FT or M, got '" + u + "'");
      c.output_unit = u == "M" ? 1.0 : 1.0 / 0.3048;
    }
  } else if (k == "distributor") {
    reads({"case"});
    c.kind = FcsKind::Distributor;
    const std::string type = n.attribute("type").value();
    if (!type.empty() && type != "inclusive" && type != "exclusive") fail(f, n, "distributor type must be inclusive or exclusive");
    c.exclusive = type == "exclusive";
    for (pugi::xml_node cs : n.children("case")) {
      FcsCase fc;
      if (pugi::xml_node t = cs.child("test")) fc.condition = condition(f, t, c);
      for (pugi::xml_node p : cs.children("property")) {
        if (!p.attribute("value")) fail(f, p, "a distributor property needs a value");
        fc.assignments.push_back({tape_.write(jsb_text(p)), input(f, p, p.attribute("value").value())});
      }
      c.cases.push_back(std::move(fc));
    }
  } else if (k == "linear_actuator") {
    reads({"set", "reset", "versus", "bias", "module", "hysteresis", "rate", "lag", "gain"});
    c.kind = FcsKind::LinearActuator;
    for (auto [child, slot] : {std::pair{"set", &c.set}, std::pair{"reset", &c.reset}, std::pair{"versus", &c.versus}})
      if (pugi::xml_node e = n.child(child)) *slot = param(f, e);
    if (pugi::xml_node b = n.child("bias")) c.linear_bias = param(f, b);
    c.module = number("module", 1.0);
    c.linear_hysteresis = number("hysteresis", 0.1);
    c.linear_rate = number("rate", 0.3);
    c.linear_lag = number("lag", 0.0);
    c.linear_gain = number("gain", 1.0);
  } else {  // accelerometer, gyro, magnetometer
    unsupported_(f, n, "<" + k + "> needs the body specific force, rates and the magnetic field as properties, which "
                       "fdmkit does not provide to JSBSim aircraft yet");
    return;
  }
  for (pugi::xml_node e : n.children()) {
    if (e.type() != pugi::node_element || is_common(e.name())) continue;
    bool known = false;
    for (const std::string& o : own) known |= o == e.name();
    if (!known) unsupported_(f, e, "unknown element of <" + k + ">");
  }
  // "-prop" parameters: a Function component of their negations runs first.
  if (!pending_negations_.empty()) {
    FcsComponent neg;
    neg.kind = FcsKind::Function;
    neg.name = c.name + " (negated parameters)";
    neg.tape_begin = tape_.here();
    for (const auto& [src, dst] : pending_negations_) tape_.emit(Op::Neg, dst, src);
    neg.tape_end = tape_.here();
    neg.result = pending_negations_.front().second;
    neg.output = tape_.temp();
    sys_.components.push_back(std::move(neg));
  }
  sys_.components.push_back(std::move(c));
}

FcsSystem JsbFcsBuilder::finish(const DaveProgram* program, const std::vector<double>& defaults,
                                const std::vector<std::string>& names, double dt) {
  FcsSystem s = std::move(sys_);
  s.signal_defaults = defaults;
  s.signal_names = names;
  s.signal_constant.assign(defaults.size(), false);
  for (std::size_t i = 0; i < defaults.size(); ++i) s.signal_constant[i] = tape_.is_constant(static_cast<int>(i));
  s.functions = program;
  fcs_assign_states(s);
  fcs_prepare(s, dt);
  return s;
}

}  // namespace fdmkit

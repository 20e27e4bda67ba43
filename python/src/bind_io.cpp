// Loading aircraft and scenarios (files or dicts), the channel catalogue, run_scenario.
#include <cstring>
#include <filesystem>
#include <sstream>

#include "bindings.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/analysis/trim_json.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/jsbsim_aircraft.hpp"
#include "fdmkit/io/jsbsim_script_reader.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/run/jsbsim_script_run.hpp"
#include "fdmkit/run/run.hpp"
#include "fdmkit/sim/simulation.hpp"

namespace fdmkit::python {
namespace fs = std::filesystem;

namespace {

bool is_path(py::handle obj) { return PyUnicode_Check(obj.ptr()) || py::hasattr(obj, "__fspath__"); }
std::string to_path(py::handle obj) { return py::str(py::module_::import("os").attr("fspath")(obj)); }

// A scenario table whose `aircraft` is an inline table: that table is compiled first (its errors
// name the dict keys) and handed to compile_scenario as the model.
Scenario compile_with_inline_aircraft(const toml::table& table, const std::string& file,
                                      const std::string& base_dir, AircraftModelPtr given) {
  if (!given) {
    if (const toml::table* ac = table["aircraft"].as_table()) given = compile_aircraft(*ac, file + ":aircraft");
  }
  return compile_scenario(table, file, base_dir, std::move(given));
}

const char* status_name(StepStatus s) {
  switch (s) {
    case StepStatus::Ok: return "ok";
    case StepStatus::NonFiniteState: return "non_finite_state";
    case StepStatus::BelowStopAltitude: return "below_stop_altitude";
    case StepStatus::GroundContact: return "ground_contact";
  }
  return "?";
}

// The fields every run's dict has (fdmkit run --json's common part).
py::dict run_summary_dict(const std::string& label, const std::string& aircraft, const RunSummary& r) {
  if (r.status == StepStatus::NonFiniteState) throw RunError("the simulation produced a non-finite state: " + r.divergence);
  py::dict d;
  d["scenario"] = label;
  d["aircraft"] = aircraft;
  d["status"] = step_status_text(r.status);
  d["end_time_s"] = r.end_time_s;
  d["steps"] = r.steps;
  d["rows"] = r.rows;
  d["csv"] = r.csv_path;
  d["created_directory"] = r.created_directory;
  d["sidecar"] = r.sidecar_path;
  // "takeoff" and "landing" as `fdmkit run --json` gives them (one JSON writer for both).
  if (r.field) {
    const nlohmann::json field = field_report_to_json(*r.field);  // alive while items() walks it
    for (const auto& [k, v] : field.items()) d[py::str(k)] = py::module_::import("json").attr("loads")(v.dump());
  }
  return d;
}

// A JSBSim run script (its events, trims and notices), as `fdmkit run SCRIPT.xml` flies it.
py::dict run_jsbsim_script_py(const std::string& path, const std::string& out, const std::string& jsbsim_root,
                              const std::vector<std::string>& jsbsim_properties, bool allow_unsupported,
                              const std::string& integrator) {
  JsbsimScriptOptions o;
  o.root = jsbsim_root;
  o.allow_unsupported = allow_unsupported;
  o.out_csv = out;  // "" writes no CSV: nothing unasked
  RunSummary r;
  JsbsimScript script;
  {
    py::gil_scoped_release nogil;
    script = load_jsbsim_script(path, o);
    if (!integrator.empty()) {
      auto k = integrator_from_name(integrator);
      if (!k) throw ModelError("", 0, "integrator", "unknown integrator '" + integrator + "'; expected " + std::string(integrator_names_text()));
      script.scenario.integrator = *k;
    }
    JsbsimRunOptions ro;
    ro.quiet = true;
    ro.jsbsim_properties = jsbsim_properties;
    r = run_jsbsim_script(script, ro);
  }
  py::dict d = run_summary_dict(path, script.scenario.aircraft->name, r);
  d["notices"] = script.notices;
  d["wall_time_s"] = r.wall_time_s;
  return d;
}

py::dict run_scenario_py(py::handle source, const std::string& out, double duration_s, double dt_s,
                         const std::string& integrator) {
  if (is_path(source) && is_jsbsim_file(to_path(source), "runscript")) {
    if (duration_s > 0.0 || dt_s > 0.0)
      throw ModelError(to_path(source), 0, "duration_s", "a JSBSim script sets its own end and dt (<run end dt>)");
    return run_jsbsim_script_py(to_path(source), out, "", {}, false, integrator);
  }
  std::string label;
  Scenario s;
  if (is_path(source)) {
    label = to_path(source);
    py::gil_scoped_release nogil;
    s = prepare(load_scenario(label));
  } else {
    s = *scenario_from(source, fs::current_path().string(), py::none(), "<dict>");
    label = s.source_file;
  }
  if (duration_s > 0.0) s.duration = duration_s;
  if (dt_s > 0.0) s.dt = dt_s;
  if (!integrator.empty()) {
    auto k = integrator_from_name(integrator);
    if (!k) throw ModelError("", 0, "integrator", "unknown integrator '" + integrator + "'; expected " + std::string(integrator_names_text()));
    s.integrator = *k;
  }
  if (!out.empty()) s.output.file = out;  // else the scenario's [output] file, or none: nothing unasked
  RunSummary r;
  {
    py::gil_scoped_release nogil;
    r = run_scenario(s);
  }
  py::dict d = run_summary_dict(label, s.aircraft->name, r);
  d["final_lat_deg"] = r.final_position.lat * units::kRadToDeg;
  d["final_lon_deg"] = r.final_position.lon * units::kRadToDeg;
  d["final_alt_msl_m"] = r.final_position.alt;
  d["final_tas_mps"] = r.final_tas_mps;
  d["clamped_table_lookups"] = r.clamped_lookups;
  py::dict sat;
  for (int c = 0; c < kControlCount; ++c)
    if (r.saturated_s[std::size_t(c)] > 0.0) sat[py::str(std::string(kControlNames[std::size_t(c)]))] = r.saturated_s[std::size_t(c)];
  d["saturated_s"] = sat;
  d["wall_time_s"] = r.wall_time_s;
  // The trimmed start in the form `fdmkit run --json` gives it (one JSON writer for both).
  if (s.trim) d["trim"] = py::module_::import("json").attr("loads")(trim_to_json(*s.trim).dump());
  return d;
}

py::dict controls_dict(const Controls& u) {
  py::dict d;
  for (int c = 0; c < kControlCount; ++c) d[py::str(std::string(kControlNames[c]))] = u.u[c];
  return d;
}

Control control_or_throw(const std::string& name) {
  auto c = control_from_name(name);
  if (!c) {
    std::string known;
    for (auto n : kControlNames) known += (known.empty() ? "" : ", ") + std::string(n);
    throw ModelError("", 0, name, "unknown control channel; expected one of " + known);
  }
  return *c;
}

// The aircraft of an Aircraft, a Scenario or a file path (for fdmkit.channels).
AircraftModelPtr channel_model_of(py::handle source) {
  if (py::isinstance<Scenario>(source)) return source.cast<const Scenario&>().aircraft;
  if (py::isinstance<Aircraft>(source)) return source.cast<const Aircraft&>().model;
  // A path: a scenario file names its aircraft, an aircraft file has none.
  const std::string path = py::str(source);
  if (parse_toml_file(path).contains("aircraft")) return scenario_from(source, "", py::none(), path)->aircraft;
  return aircraft_from(source, "");
}

}  // namespace

const std::vector<Channel>& ChannelSet::resolve(const AircraftModel& model) const {
  if (model_ != &model) {
    channels_ = resolve_channels(model, requested, "");
    model_ = &model;
  }
  return channels_;
}

std::vector<std::string> ChannelSet::names() const {
  if (!model_) return requested;
  std::vector<std::string> v;
  for (const Channel& c : channels_) v.emplace_back(c.name);
  return v;
}

AircraftModelPtr aircraft_from(py::handle source, const std::string& file) {
  if (py::isinstance<Aircraft>(source)) return source.cast<const Aircraft&>().model;
  if (is_path(source)) {
    const std::string path = to_path(source);
    py::gil_scoped_release nogil;
    return load_aircraft(path);
  }
  toml::table t = dict_to_table(source, file);
  py::gil_scoped_release nogil;
  return compile_aircraft(t, file);
}

ScenarioPtr scenario_from(py::handle source, const std::string& base_dir, py::handle aircraft,
                          const std::string& file) {
  // A given aircraft is compiled once and used as it is (compile_scenario with a model): the
  // scenario's own aircraft file is then not read at all.
  AircraftModelPtr given;
  if (!aircraft.is_none()) given = aircraft_from(aircraft, "<aircraft dict>");
  ScenarioPtr s;
  if (py::isinstance<Scenario>(source)) {
    s = std::make_shared<Scenario>(source.cast<const Scenario&>());
    if (given) {
      s->aircraft = given;
      s->aircraft_file = given->source_file;
    }
  } else if (is_path(source)) {
    const std::string path = to_path(source);
    py::gil_scoped_release nogil;
    if (is_jsbsim_file(path, "runscript")) {
      if (given) throw ModelError(path, 0, "aircraft", "a JSBSim script names its own aircraft (<use aircraft=...>)");
      return std::make_shared<Scenario>(load_jsbsim_script(path).scenario);
    }
    if (given) s = std::make_shared<Scenario>(prepare(compile_scenario(parse_toml_file(path), path, fs::path(path).parent_path().string(), given)));
    else s = std::make_shared<Scenario>(prepare(load_scenario(path)));
  } else {
    toml::table t = dict_to_table(source, file);
    const std::string dir = base_dir.empty() ? fs::current_path().string() : base_dir;
    py::gil_scoped_release nogil;
    s = std::make_shared<Scenario>(prepare(compile_with_inline_aircraft(t, file, dir, given)));
  }
  return s;
}

ChannelSet channels_from(py::handle names) {
  if (py::isinstance<ChannelSet>(names)) return names.cast<ChannelSet>();
  std::vector<std::string> v;
  if (!names.is_none()) {
    if (PyUnicode_Check(names.ptr())) v.push_back(names.cast<std::string>());
    else v = names.cast<std::vector<std::string>>();
    if (v.empty()) throw ModelError("", 0, "channels", "expected at least one channel name (None for all)");
    for (const std::string& n : v)
      if (!is_channel_name(n))
        throw ModelError("", 0, "channels", "unknown column '" + n + "' (fdmkit.channels(aircraft) lists an aircraft's)");
  }
  return ChannelSet{v};
}

void state_from_row(const double* row, State& x) {
  std::copy(row, row + x.x.size(), x.x.begin());
  std::copy(row + x.x.size(), row + x.x.size() + x.d.size(), x.d.begin());
}

void state_to_row(const State& x, double* row) {
  std::copy(x.x.begin(), x.x.end(), row);
  std::copy(x.d.begin(), x.d.end(), row + x.x.size());
}

py::array_t<double> state_to_array(const State& x) {
  py::array_t<double> a(static_cast<py::ssize_t>(x.x.size() + x.d.size()));
  state_to_row(x, a.mutable_data());
  return a;
}

State state_from_array(py::handle obj, const StateLayout& layout, const char* what) {
  State x(layout);
  const std::size_t n = x.x.size() + x.d.size();
  const std::string sizes = std::to_string(n) + " doubles: this aircraft's " + std::to_string(x.x.size()) +
                            " continuous states and " + std::to_string(x.d.size()) + " discrete values";
  if (PyBytes_Check(obj.ptr())) {
    const std::string b = obj.cast<std::string>();
    if (b.size() != n * sizeof(double))
      throw ModelError("", 0, what, "expected " + std::to_string(n * sizeof(double)) + " bytes (" + sizes + ")");
    std::vector<double> v(n);
    std::memcpy(v.data(), b.data(), b.size());
    state_from_row(v.data(), x);
    return x;
  }
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
    throw ModelError("", 0, what, "expected an array of " + sizes);
  state_from_row(a.data(), x);
  return x;
}

void bind_io(py::module_& m) {
  py::enum_<StepStatus>(m, "StepStatus", "Why a step or run ended.")
      .value("ok", StepStatus::Ok)
      .value("non_finite_state", StepStatus::NonFiniteState)
      .value("below_stop_altitude", StepStatus::BelowStopAltitude)
      .value("ground_contact", StepStatus::GroundContact);
  m.def("status_text", [](StepStatus s) { return std::string(step_status_text(s)); },
        "The CLI's text for a StepStatus ('completed', 'stopped: ...').");
  m.def("status_name", [](StepStatus s) { return std::string(status_name(s)); });

  py::class_<Aircraft>(m, "Aircraft",
                       "An immutable, validated aircraft model (SI inside), shared read-only by every\n"
                       "simulation made from it. Build with load_aircraft(path or dict).")
      .def_property_readonly("name", [](const Aircraft& a) { return a.model->name; })
      .def_property_readonly("source_file", [](const Aircraft& a) { return a.model->source_file; })
      .def_property_readonly("mass_kg", [](const Aircraft& a) { return a.model->mass.mass; })
      .def_property_readonly("state_names", [](const Aircraft& a) { return state_names(a.model->layout); },
                             "Names of the state array's elements: the continuous states (rigid body, then the\n"
                             "sub-states this aircraft has), then the discrete values (turbulence, latches).")
      .def_property_readonly("state_size", [](const Aircraft& a) {
        return a.model->layout.continuous + a.model->layout.discrete; }, "Length of its state arrays.")
      .def_property_readonly("continuous_state_size", [](const Aircraft& a) { return a.model->layout.continuous; },
                             "How many of the state array's elements are integrated (the first ones).")
      .def_property_readonly("cg_m", [](const Aircraft& a) {
        const Vec3& c = a.model->mass.cg_B;
        return std::vector<double>{c.x(), c.y(), c.z()};
      }, "Centre of mass from the body reference origin, body axes, m.")
      .def_property_readonly("inertia_kgm2", [](const Aircraft& a) {
        py::array_t<double> I({3, 3});
        auto r = I.mutable_unchecked<2>();
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) r(i, j) = a.model->mass.inertia_B(i, j);
        return I;
      }, "Inertia tensor about the centre of mass, body axes, kg m^2.")
      .def_property_readonly("wing_area_m2", [](const Aircraft& a) { return a.model->reference.area; })
      .def_property_readonly("span_m", [](const Aircraft& a) { return a.model->reference.span; })
      .def_property_readonly("chord_m", [](const Aircraft& a) { return a.model->reference.chord; })
      .def_property_readonly("engine_count", [](const Aircraft& a) { return a.model->engines.size(); })
      .def_property_readonly("control_limits", [](const Aircraft& a) {
        py::dict d;
        for (int c = 0; c < kControlCount; ++c)
          d[py::str(std::string(kControlNames[c]))] = py::make_tuple(a.model->limits.lo[c], a.model->limits.hi[c]);
        return d;
      }, "{control name: (min, max)} in the channel's SI unit.")
      .def("__repr__", [](const Aircraft& a) { return "<fdmkit.Aircraft '" + a.model->name + "'>"; });

  m.def("load_aircraft", [](py::handle source, const std::string& file) { return Aircraft{aircraft_from(source, file)}; },
        py::arg("source"), py::arg("file") = "<dict>",
        "Loads and validates an aircraft from a TOML file (path) or from a dict with the same keys\n"
        "(docs/aircraft-format.md). `file` labels the errors of a dict. Raises ValueError (ModelError)\n"
        "naming the file, line and key at fault.");

  py::class_<Scenario, ScenarioPtr>(m, "Scenario",
                                   "A scenario: aircraft, environment, initial condition, inputs, integrator and\n"
                                   "output settings. Build with load_scenario(path or dict). Settable fields are\n"
                                   "copied into every Simulation made afterwards.")
      .def_readonly("name", &Scenario::name)
      .def_readonly("source_file", &Scenario::source_file)
      .def_readonly("aircraft_file", &Scenario::aircraft_file)
      .def_property("aircraft", [](const Scenario& s) { return Aircraft{s.aircraft}; },
                    [](Scenario& s, const Aircraft& a) { s.aircraft = a.model; s.aircraft_file = a.model->source_file; })
      .def_readwrite("duration_s", &Scenario::duration)
      .def_readwrite("dt_s", &Scenario::dt)
      .def_property("integrator", [](const Scenario& s) { return std::string(integrator_name(s.integrator)); },
                    [](Scenario& s, const std::string& n) {
                      auto k = integrator_from_name(n);
                      if (!k) throw ModelError("", 0, "integrator", "unknown integrator '" + n + "'; expected " + std::string(integrator_names_text()));
                      s.integrator = *k;
                    })
      .def_property("stop_below_alt_msl_m",
                    [](const Scenario& s) -> py::object {
                      if (s.stop_below_alt_msl > -1e29) return py::float_(s.stop_below_alt_msl);
                      return py::none();
                    },
                    [](Scenario& s, py::object v) { s.stop_below_alt_msl = v.is_none() ? -1e30 : v.cast<double>(); },
                    "The run ends when the altitude drops below this (None: never).")
      .def_readwrite("turbulence_stream", &Scenario::turbulence_stream,
                     "Index of the turbulence random stream (of the file's seed): independent gusts per run.")
      .def_readwrite("ground_alt_msl_m", &Scenario::ground_alt_msl,
                     "Terrain height under the aircraft; the turbulence uses the height above it.")
      .def_property_readonly("has_turbulence", [](const Scenario& s) { return s.env.wind.turbulence().has_value(); })
      .def_property("output_file", [](const Scenario& s) { return s.output.file; },
                    [](Scenario& s, const std::string& f) { s.output.file = f; })
      .def_property("output_rate_hz", [](const Scenario& s) { return s.output.rate_hz; },
                    [](Scenario& s, double r) {
                      if (!(r > 0.0)) throw ModelError("", 0, "output_rate_hz", "expected a rate > 0");
                      s.output.rate_hz = r;
                    })
      .def_property("output_columns", [](const Scenario& s) { return s.output.columns; },
                    [](Scenario& s, const std::vector<std::string>& c) {
                      resolve_channels(*s.aircraft, c, s.source_file);
                      s.output.columns = c;
                    })
      .def_property_readonly("earth", [](const Scenario& s) {
        switch (s.env.earth.shape) {
          case EarthShape::Flat: return "flat";
          case EarthShape::Spherical: return "spherical";
          case EarthShape::Ellipsoid: return "wgs84";
        }
        return "?";
      })
      .def_property_readonly("base_controls", [](const Scenario& s) { return controls_dict(s.base_controls); },
                             "{control name: value} before the input schedule, SI units.")
      .def("set_base_control", [](Scenario& s, const std::string& name, double v) { s.base_controls[control_or_throw(name)] = v; },
           py::arg("name"), py::arg("value"))
      .def_property_readonly("state_names", [](const Scenario& s) { return state_names(s.aircraft->layout); },
                             "Names of the state array's elements (continuous states, then discrete values).")
      .def("initial_state", [](const Scenario& s) { return state_to_array(Simulation(s).state()); },
           "The 64-element state at the initial condition (layout: Simulation.state).")
      .def("copy", [](const Scenario& s) { return std::make_shared<Scenario>(s); })
      .def_property_readonly("trim", &scenario_trim,
                             "The TrimResult the scenario starts from (its [trim] section, solved by the\n"
                             "loader, or with_trim), or None.")
      .def("with_trim", [](const Scenario& s, py::handle trim) { return scenario_with_trim(s, trim); }, py::arg("trim"),
           "A copy starting from a TrimResult (fdmkit.trim): its attitude, velocity, rates, altitude and\n"
           "base controls (latitude and longitude stay).")
      .def("__repr__", [](const Scenario& s) { return "<fdmkit.Scenario '" + s.name + "'>"; });

  m.def("load_scenario",
        [](py::handle source, const std::string& base_dir, py::handle aircraft, const std::string& file) {
          return scenario_from(source, base_dir, aircraft, file);
        },
        py::arg("source"), py::arg("base_dir") = "", py::arg("aircraft") = py::none(), py::arg("file") = "<dict>",
        "Loads a scenario from a TOML file (path) or a dict with the same keys\n"
        "(or a JSBSim run script: its aircraft, initial condition, Earth and dt; its events run only\n"
        "through run_jsbsim_script / run_scenario)\n"
        "(docs/scenario-format.md). For a dict, `base_dir` resolves the relative aircraft path\n"
        "(default: the working directory), its 'aircraft' may also be an inline aircraft dict, and\n"
        "`file` labels errors. `aircraft` (Aircraft, path or dict) is used instead of the scenario's\n"
        "own aircraft, which is then not read at all (its control values are checked against the given\n"
        "one): load or disperse one Aircraft and reuse it across many scenarios without recompiling.");

  m.def("_unit_factors", [] {
        // The unit suffixes the files accept, per quantity, and their factors to SI: keyword
        // arguments take the same (fdmkit.trim(..., tas_kt=48)).
        py::dict d;
        for (const auto& [name, dim] : {std::pair{"length", Dim::Length}, std::pair{"speed", Dim::Speed},
                                        std::pair{"angle", Dim::Angle}, std::pair{"angular_rate", Dim::AngularRate}}) {
          py::dict f;
          for (const UnitFactor& u : units_for(dim)) f[py::str(std::string(u.suffix))] = u.to_si;
          d[name] = f;
        }
        return d;
      });
  m.def("read_toml", [](py::handle path) {
          const std::string p = to_path(path);
          toml::table t;
          {
            py::gil_scoped_release nogil;
            t = parse_toml_file(p);
          }
          return table_to_dict(t);
        }, py::arg("path"),
        "Parses a TOML file into a dict (with the loader's syntax errors: ValueError naming file:line).");
  m.def("to_toml", [](py::handle dict) {
          std::ostringstream os;
          os << dict_to_table(dict, "<dict>") << "\n";
          return os.str();
        }, py::arg("dict"), "The TOML text of a dict (the inverse of read_toml).");

  py::class_<ChannelSet>(m, "ChannelSet",
                         "Output channels resolved once by name (sim/output_channels.hpp), for fast sampling.")
      .def(py::init([](py::handle names) { return channels_from(names); }), py::arg("names") = py::none(),
           "names: a list of channel names, or None for every channel. Unknown names raise ValueError.")
      .def_property_readonly("names", &ChannelSet::names)
      .def("__len__", [](const ChannelSet& c) { return c.names().size(); });

  m.def("channels", [](py::handle source) {
          std::vector<std::pair<std::string, std::string>> v;
          const AircraftModelPtr model = source.is_none() ? nullptr : channel_model_of(source);
          const std::vector<Channel> all = model ? model_channels(*model) : model_channels(AircraftModel{});
          for (const auto& c : all) v.emplace_back(c.name, c.description);
          return v;
        }, py::arg("aircraft") = py::none(),
        "The output channels of an aircraft (an Aircraft, a Scenario or a path) as (name with unit suffix,\n"
        "description), in CSV column order; without one, those every aircraft has (each contact point,\n"
        "tank and engine adds its own: gear_normal_0_n, fuel_0_kg, engine_0_thrust_n, ...).");
  m.def("control_names", [] {
          std::vector<std::string> v;
          for (auto n : kControlNames) v.emplace_back(n);
          return v;
        }, "The control channel names (with units), in the order of the controls arrays.");

  m.def("run_jsbsim_script", &run_jsbsim_script_py, py::arg("path"), py::arg("out") = "", py::arg("jsbsim_root") = "",
        py::arg("jsbsim_properties") = std::vector<std::string>{}, py::arg("allow_unsupported") = false,
        py::arg("integrator") = "",
        "Flies a JSBSim run script as `fdmkit run SCRIPT.xml` does (its events, trims and property\n"
        "settings; docs/jsbsim.md): writes the CSV (out, else out/<script>.csv; `jsbsim_properties` adds\n"
        "columns named by JSBSim properties in JSBSim's units) and its JSON sidecar, and returns a dict\n"
        "with the status, end time, rows, paths, the reader's notices and the wall time. The JSBSim root\n"
        "defaults to the nearest folder above the script holding aircraft/. run_scenario(path) of a\n"
        "script does the same with the defaults.");

  m.def("run_scenario", &run_scenario_py, py::arg("scenario"), py::arg("out") = "", py::arg("duration_s") = 0.0,
        py::arg("dt_s") = 0.0, py::arg("integrator") = "",
        "Runs a scenario exactly like `fdmkit run`: writes the CSV (out, else the scenario's file,\n"
        "else out/<name>.csv) and its JSON sidecar, and returns the dict `fdmkit run --json` prints.\n"
        "duration_s, dt_s and integrator override the scenario when given. Raises RuntimeError if the\n"
        "state became non-finite.");
}

// Used by bind_simulation.cpp.
Control control_by_name(const std::string& name) { return control_or_throw(name); }
py::dict controls_to_dict(const Controls& u) { return controls_dict(u); }

}  // namespace fdmkit::python

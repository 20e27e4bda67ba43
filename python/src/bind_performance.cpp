// Point-mass performance for fdmkit.perf (python/fdmkit/perf.py): the parameter-set model and
// performance::report, the function behind `fdmkit perf KIND --json`, so Python gets the same
// keys and numbers as the command. The GIL is released while the sweeps run.
#include <sstream>

#include "bindings.hpp"
#include "fdmkit/analysis/performance/parameter_file.hpp"
#include "fdmkit/analysis/performance/report.hpp"
#include "fdmkit/io/error.hpp"

namespace fdmkit::python {
namespace {

namespace perf = fdmkit::performance;
using PerfModelPtr = std::shared_ptr<perf::PerformanceModel>;

bool is_path(py::handle obj) { return PyUnicode_Check(obj.ptr()) || py::hasattr(obj, "__fspath__"); }
std::string to_path(py::handle obj) { return py::str(py::module_::import("os").attr("fspath")(obj)); }

PerfModelPtr perf_model_from(py::handle source, const std::string& file) {
  if (py::isinstance<perf::PerformanceModel>(source)) return source.cast<PerfModelPtr>();
  if (is_path(source)) {
    const std::string path = to_path(source);
    py::gil_scoped_release nogil;
    return std::make_shared<perf::PerformanceModel>(perf::load_performance_model(path));
  }
  // A dict with the parameter file's keys: through TOML text, so the same parser checks it.
  std::ostringstream text;
  text << dict_to_table(source, file);
  return std::make_shared<perf::PerformanceModel>(perf::parse_performance_model(text.str(), file));
}

const char* engine_name(perf::EngineKind k) {
  switch (k) {
    case perf::EngineKind::jet: return "jet";
    case perf::EngineKind::propeller: return "propeller";
    case perf::EngineKind::none: return "none";
  }
  return "none";
}

perf::ReportOptions options_from(const py::kwargs& kw, const std::string& file) {
  perf::ReportOptions o;
  o.file = file;
  for (auto item : kw) {
    const std::string k = item.first.cast<std::string>();
    py::handle v = item.second;
    if (v.is_none()) continue;  // not given: the kind's default
    if (k == "weight_n") o.weight_n = v.cast<double>();
    else if (k == "alt_m") o.alt_m = v.cast<double>();
    else if (k == "temperature_offset_k") o.temperature_offset_k = v.cast<double>();
    else if (k == "points") o.points = v.cast<int>();
    else if (k == "tas_mps") o.tas_mps = v.cast<double>();
    else if (k == "max_alt_m") o.max_alt_m = v.cast<double>();
    else if (k == "schedule") o.schedule = v.cast<std::string>();
    else if (k == "cl") o.cl = v.cast<double>();
    else if (k == "dt_s") o.dt_s = v.cast<double>();
    else if (k == "fuel_kg") o.fuel_kg = v.cast<double>();
    else if (k == "height_m") o.height_m = v.cast<double>();
    else if (k == "bank_deg") o.bank_deg = v.cast<double>();
    else if (k == "load_factor") o.load_factor = v.cast<double>();
    else if (k == "push_load_factor") o.push_load_factor = v.cast<double>();
    else
      throw ModelError("", 0, k,
                       "unknown performance option; expected weight_n, alt_m, temperature_offset_k, points, tas_mps, "
                       "max_alt_m, schedule, cl, dt_s, fuel_kg, height_m, bank_deg, load_factor or push_load_factor");
  }
  return o;
}

}  // namespace

void bind_performance(py::module_& m) {
  using PM = perf::PerformanceModel;
  py::class_<PM, std::shared_ptr<PM>>(m, "PerformanceModel",
                                      "A point-mass performance model from a parameter set (aircraft/perf/*.toml,\n"
                                      "docs/performance_parameters.md): polar CD = CD0 + k CL^2, CL limits, thrust, fuel,\n"
                                      "load limits and speeds, SI. Build with fdmkit.perf.load(path or dict).")
      .def_readonly("name", &PM::name)
      .def_readonly("source_file", &PM::source_file)
      .def_readonly("weight_n", &PM::weight_n)
      .def_readonly("wing_area_m2", &PM::wing_area_m2)
      .def_readonly("aspect_ratio", &PM::aspect_ratio)
      .def_readonly("oswald_efficiency", &PM::oswald_efficiency)
      .def_readonly("cd0", &PM::cd0)
      .def_readonly("cl_max", &PM::cl_max)
      .def_readonly("cl_min", &PM::cl_min)
      .def_readonly("lift_curve_slope_per_rad", &PM::lift_curve_slope_per_rad)
      .def_readonly("fuel_mass_kg", &PM::fuel_mass_kg)
      .def_readonly("limit_load_factor_positive", &PM::limit_load_factor_positive)
      .def_readonly("limit_load_factor_negative", &PM::limit_load_factor_negative)
      .def_readonly("max_speed_mps", &PM::max_speed_mps)
      .def_readonly("max_dive_speed_mps", &PM::max_dive_speed_mps)
      .def_readonly("cruise_altitude_m", &PM::cruise_altitude_m)
      .def_property_readonly("engine", [](const PM& p) { return std::string(engine_name(p.propulsion.kind)); })
      .def_property_readonly("induced_drag_factor", &PM::induced_drag_factor, "k = 1 / (pi e AR).")
      .def_property_readonly("zero_fuel_weight_n", &PM::zero_fuel_weight_n)
      .def("drag_coefficient", &PM::drag_coefficient, py::arg("cl"), py::arg("tas_mps") = 0.0, py::arg("alt_m") = 0.0,
           "CD at a lift coefficient.")
      .def("__repr__", [](const PM& p) { return "<fdmkit.perf.PerformanceModel '" + p.name + "'>"; });

  m.def("load_performance_model",
        [](py::handle source, const std::string& file) { return perf_model_from(source, file); },
        py::arg("source"), py::arg("file") = "<dict>",
        "A PerformanceModel from a parameter file (path) or a dict with its keys; errors name the key.");

  m.def("perf_kinds", &perf::report_kinds, "The kinds perf_report accepts (the `fdmkit perf` subcommands).");

  m.def("perf_report",
        [](const std::string& kind, py::handle model, const py::kwargs& kw) {
          const PerfModelPtr pm = perf_model_from(model, "<dict>");
          const perf::ReportOptions o = options_from(kw, pm->source_file);
          nlohmann::json j;
          {
            py::gil_scoped_release nogil;
            j = perf::report(kind, *pm, o);
          }
          return json_to_py(j);
        },
        py::arg("kind"), py::arg("model"),
        "The object `fdmkit perf KIND MODEL --json` prints, as a dict (number lists as NumPy arrays).\n"
        "kind: thrust-curve, power-curve, stall, ld, range, endurance, glide, turn, pullup, vn, climb,\n"
        "ceiling. model: a PerformanceModel, a parameter file or a dict. Options (the command's flags,\n"
        "unit-suffixed; None or absent: the default): weight_n, alt_m, temperature_offset_k, points,\n"
        "tas_mps, max_alt_m, schedule ('constant-cl' or 'constant-speed'), cl, dt_s, fuel_kg,\n"
        "height_m, bank_deg, load_factor, push_load_factor.");
}

}  // namespace fdmkit::python

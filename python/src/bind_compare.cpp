// fdmkit.compare(run_csv, reference_csv, ...): `fdmkit compare` from Python, returning its
// --json object as a dict (series as NumPy arrays when asked for).
#include <optional>

#include "bindings.hpp"
#include "fdmkit/io/compare.hpp"
#include "fdmkit/io/compare_json.hpp"
#include "fdmkit/io/error.hpp"

namespace fdmkit::python {
namespace {

std::string path_of(py::handle obj) { return py::str(py::module_::import("os").attr("fspath")(obj)); }

py::object compare_py(py::handle run_csv, py::handle reference_csv, py::object map, py::object tolerances,
                      std::optional<std::pair<double, double>> window_s, std::vector<std::string> channels,
                      bool series) {
  CompareOptions opt;
  const std::string run = path_of(run_csv), ref = path_of(reference_csv);
  std::string map_file, tol_file;
  if (!map.is_none()) map_file = path_of(map);
  if (!tolerances.is_none()) tol_file = path_of(tolerances);
  if (window_s) {
    if (!(window_s->first < window_s->second))
      throw ModelError("", 0, "window_s", "expected (A, B) with A < B, got (" + std::to_string(window_s->first) + ", " +
                                              std::to_string(window_s->second) + ")");
    opt.window_start_s = window_s->first;
    opt.window_end_s = window_s->second;
  }
  opt.channels = std::move(channels);
  opt.keep_series = series;
  CompareResult r;
  {
    py::gil_scoped_release nogil;
    if (!map_file.empty()) opt.map = read_compare_map(map_file);
    if (!tol_file.empty()) opt.tolerances = read_tolerances(tol_file);
    r = compare_files(run, ref, opt);
  }
  return json_to_py(compare_json(r, series));
}

}  // namespace

void bind_compare(py::module_& m) {
  m.def("compare", &compare_py, py::arg("run_csv"), py::arg("reference_csv"), py::arg("map") = py::none(),
        py::arg("tolerances") = py::none(), py::arg("window_s") = py::none(),
        py::arg("channels") = std::vector<std::string>{}, py::arg("series") = false,
        "Compare a run's CSV with a reference channel by channel, as `fdmkit compare` (docs/compare.md).\n"
        "map, tolerances: TOML file paths; window_s: (A, B) seconds; channels: compare only these;\n"
        "series: include each channel's resampled series (time_s, run, reference, band).\n"
        "Returns the command's --json object as a dict ('pass', 'verdict', 'channels', ...);\n"
        "bad input raises fdmkit.ModelError.");
}

}  // namespace fdmkit::python

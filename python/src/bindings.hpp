#pragma once
// Shared pieces of the _fdmkit extension module: dict <-> TOML conversion, scenario and
// aircraft handles, and the per-area binding functions called from module.cpp.
#include <memory>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <toml++/toml.h>
#include <nlohmann/json_fwd.hpp>

#include "fdmkit/model/aircraft_model.hpp"
#include "fdmkit/sim/output_channels.hpp"
#include "fdmkit/sim/scenario.hpp"

namespace fdmkit {
struct TrimResult;
}

namespace fdmkit::python {

namespace py = pybind11;

// An immutable aircraft model, shared by every simulation made from it.
struct Aircraft {
  AircraftModelPtr model;
};

using ScenarioPtr = std::shared_ptr<Scenario>;

// A list of output channels by name (empty: every channel of the model). The channels depend on
// the aircraft (its contact points, tanks and engines), so they are resolved for a model on first
// use and kept for the next calls with the same model.
struct ChannelSet {
  explicit ChannelSet(std::vector<std::string> names) : requested(std::move(names)) {}
  std::vector<std::string> requested;
  const std::vector<Channel>& resolve(const AircraftModel& model) const;
  std::vector<std::string> names() const;  // the resolved names (or the requested before any use)
 private:
  mutable const AircraftModel* model_ = nullptr;
  mutable std::vector<Channel> channels_;
};

// Python dict (nested dicts, lists, bool, int, float, str, NumPy scalars/arrays) -> TOML table.
// `file` labels errors (ModelError naming the key path).
toml::table dict_to_table(py::handle dict, const std::string& file);
// TOML table -> Python dict (dates and times become strings).
py::dict table_to_dict(const toml::table& table);

// A scenario from a Scenario, a path (str or os.PathLike) or a dict.
ScenarioPtr scenario_from(py::handle source, const std::string& base_dir, py::handle aircraft,
                          const std::string& file);
// An aircraft from an Aircraft, a path or a dict.
AircraftModelPtr aircraft_from(py::handle source, const std::string& file);
// A channel list from None (all), a ChannelSet or a sequence of names.
ChannelSet channels_from(py::handle names);

// NumPy helpers for State: one flat array, the continuous states then the discrete values, in the
// model's layout (Aircraft.state_names).
py::array_t<double> state_to_array(const State& x);
State state_from_array(py::handle obj, const StateLayout& layout, const char* what);
// The state array's element names: the layout's continuous names, then its discrete names.
inline std::vector<std::string> state_names(const StateLayout& l) {
  std::vector<std::string> v = l.continuous_names;
  v.insert(v.end(), l.discrete_names.begin(), l.discrete_names.end());
  return v;
}
// Row i of an (N, size) array into x (of the layout's sizes), and back.
void state_from_row(const double* row, State& x);
void state_to_row(const State& x, double* row);

// Control channels by boundary name (ValueError listing the known names).
Control control_by_name(const std::string& name);
py::dict controls_to_dict(const Controls& u);

// The CLI's --json objects as Python values (json_py.cpp): dicts, NumPy arrays, lists.
py::object json_to_py(const nlohmann::json& j);

// fdmkit.TrimError (bind_analysis.cpp): raises it for a C++ TrimError thrown outside trim() (the
// translator in module.cpp), with its message and .result (a TrimResult without its aircraft).
[[noreturn]] void raise_trim_error(const TrimResult& r, const std::string& message);
// A copy of the scenario started from a trim (a fdmkit.TrimResult): apply_trim.
ScenarioPtr scenario_with_trim(const Scenario& s, py::handle trim);
// The TrimResult the scenario starts from (its [trim] section, or with_trim), or None.
py::object scenario_trim(const Scenario& s);

void bind_io(py::module_& m);
void bind_simulation(py::module_& m);
void bind_batch(py::module_& m);
void bind_analysis(py::module_& m);
void bind_performance(py::module_& m);
void bind_compare(py::module_& m);

}  // namespace fdmkit::python

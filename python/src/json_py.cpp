// nlohmann::json (the objects the CLI prints with --json) -> Python: objects become dicts, arrays
// of numbers NumPy arrays (arrays of equal-length number arrays 2-D), arrays of booleans NumPy
// bool arrays, null None. So a Python result has the same keys and numbers as the command's JSON.
#include <nlohmann/json.hpp>

#include "bindings.hpp"

namespace fdmkit::python {
namespace {

bool all_numbers(const nlohmann::json& a) {
  for (const auto& x : a)
    if (!x.is_number()) return false;
  return true;
}

bool all_booleans(const nlohmann::json& a) {
  for (const auto& x : a)
    if (!x.is_boolean()) return false;
  return true;
}

// Rows of numbers, all of one length (a matrix).
bool is_matrix(const nlohmann::json& a) {
  if (a.empty() || !a[0].is_array() || a[0].empty()) return false;
  const std::size_t n = a[0].size();
  for (const auto& r : a)
    if (!r.is_array() || r.size() != n || !all_numbers(r)) return false;
  return true;
}

}  // namespace

py::object json_to_py(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = json_to_py(it.value());
      return d;
    }
    case nlohmann::json::value_t::array: {
      if (!j.empty() && all_numbers(j)) {
        py::array_t<double> a(static_cast<py::ssize_t>(j.size()));
        double* p = a.mutable_data();
        for (const auto& x : j) *p++ = x.get<double>();
        return a;
      }
      if (!j.empty() && all_booleans(j)) {
        py::array_t<bool> a(static_cast<py::ssize_t>(j.size()));
        bool* p = a.mutable_data();
        for (const auto& x : j) *p++ = x.get<bool>();
        return a;
      }
      if (is_matrix(j)) {
        const auto rows = static_cast<py::ssize_t>(j.size()), cols = static_cast<py::ssize_t>(j[0].size());
        py::array_t<double> a({rows, cols});
        double* p = a.mutable_data();
        for (const auto& r : j)
          for (const auto& x : r) *p++ = x.get<double>();
        return a;
      }
      py::list l;
      for (const auto& x : j) l.append(json_to_py(x));
      return l;
    }
    default: return py::none();  // binary, discarded: not produced by fdmkit
  }
}

}  // namespace fdmkit::python

#pragma once
// A comparison as JSON: the `--json` output of `fdmkit compare`, Python's fdmkit.compare dict,
// and (with the series) what python/fdmkit/compare_plot.py draws.
#include <nlohmann/json.hpp>

#include "fdmkit/io/compare.hpp"

namespace fdmkit {

nlohmann::json compare_json(const CompareResult& r, bool with_series = false);

}  // namespace fdmkit

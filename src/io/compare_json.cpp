#include "fdmkit/io/compare_json.hpp"

namespace fdmkit {

nlohmann::json compare_json(const CompareResult& r, bool with_series) {
  using nlohmann::json;
  json channels = json::array();
  for (const ChannelResult& c : r.channels) {
    json j = {{"channel", c.channel},
              {"run_column", c.run_column},
              {"reference_column", c.reference_column},
              {"matched_by", c.matched_by},
              {"run_scale", c.run_scale},
              {"run_offset", c.run_offset},
              {"reference_scale", c.reference_scale},
              {"reference_offset", c.reference_offset},
              {"wrap_period", c.period},
              {"tolerance", {{"abs", c.tolerance.abs}, {"rel", c.tolerance.rel}, {"time_shift_s", c.tolerance.time_shift_s},
                             {"from", c.tolerance_from}}},
              {"samples", c.samples},
              {"gaps", c.gaps},
              {"max_abs_diff", c.max_abs_diff},
              {"max_abs_diff_time_s", c.max_abs_diff_time_s},
              {"rms_diff", c.rms_diff},
              {"mean_diff", c.mean_diff},
              {"worst_excess", c.worst_excess},
              {"worst_time_s", c.worst_time_s},
              {"worst_run", c.worst_run},
              {"worst_reference", c.worst_reference},
              {"worst_band", c.worst_band},
              {"outside", c.outside},
              {"pass", c.pass}};
    if (with_series)
      j["series"] = {{"time_s", c.series.time_s}, {"run", c.series.run}, {"reference", c.series.reference},
                     {"band", c.series.band}};
    channels.push_back(std::move(j));
  }
  return {{"command", "compare"},
          {"run", r.run_file},
          {"reference", r.reference_file},
          {"run_time_column", r.run_time_column},
          {"reference_time_column", r.reference_time_column},
          {"start_s", r.start_s},
          {"end_s", r.end_s},
          {"channels", channels},
          {"compared", r.channels.size()},
          {"failed", r.failed()},
          {"run_unpaired", r.run_unpaired},
          {"reference_unpaired", r.reference_unpaired},
          {"tolerances_unused", r.tolerances_unused},
          {"verdict", r.pass ? "pass" : "fail"},
          {"pass", r.pass}};
}

}  // namespace fdmkit

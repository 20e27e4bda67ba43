// `fdmkit compare RUN.csv REFERENCE.csv [--map M.toml] [--tolerances T.toml] [--window-s A,B]
// [--channels a,b] [--plot F.png] [--json]`: a run against a reference channel by channel, each
// held to its tolerance band; exit status 0 when every channel is in its band, 1 when one is not,
// 2 for bad input. Method and file formats: docs/compare.md.
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "cli_util.hpp"
#include "command_registry.hpp"
#include "fdmkit/io/compare.hpp"
#include "fdmkit/io/compare_json.hpp"
#include "fdmkit/io/error.hpp"
#include "python_module.hpp"

namespace fdmkit::cli {
namespace {

struct Args {
  std::string run, reference, map, tolerances, window, channels, plot;
  bool json = false;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ','))
    if (!cell.empty()) v.push_back(cell);
  return v;
}

void parse_window(const std::string& text, CompareOptions& opt) {
  const auto cells = split(text);
  const auto number = [&](const std::string& s) {
    try {
      std::size_t used = 0;
      const double x = std::stod(s, &used);
      if (used == s.size() && std::isfinite(x)) return x;
    } catch (const std::exception&) {
    }
    throw ModelError("", 0, "--window-s", "expected A,B in seconds (e.g. 0,60), got '" + text + "'");
  };
  if (cells.size() != 2 || text.find(',') == std::string::npos)
    throw ModelError("", 0, "--window-s", "expected A,B in seconds (e.g. 0,60), got '" + text + "'");
  opt.window_start_s = number(cells[0]);
  opt.window_end_s = number(cells[1]);
  if (!(*opt.window_start_s < *opt.window_end_s))
    throw ModelError("", 0, "--window-s", fmt::format("expected A < B, got {},{}", cells[0], cells[1]));
}

void print_report(const CompareResult& r) {
  fmt::print("{} against {}: {:g} .. {:g} s, {} channels\n", r.run_file, r.reference_file, r.start_s, r.end_s,
             r.channels.size());
  fmt::print("  {:<22} {:>7} {:>12} {:>9} {:>12} {:>22} {:>12} {:>9}  {}\n", "channel", "samples", "max|diff|", "at_s",
             "rms", "band abs+rel|ref|,dt", "worst_excess", "at_s", "verdict");
  for (const ChannelResult& c : r.channels) {
    std::string band = fmt::format("{:g}+{:g}", c.tolerance.abs, c.tolerance.rel);
    if (c.tolerance.time_shift_s > 0) band += fmt::format(",{:g}s", c.tolerance.time_shift_s);
    fmt::print("  {:<22} {:>7} {:>12.5g} {:>9.3f} {:>12.5g} {:>22} {:>12.5g} {:>9.3f}  {}\n", c.channel, c.samples,
               c.max_abs_diff, c.max_abs_diff_time_s, c.rms_diff, band, c.worst_excess, c.worst_time_s,
               c.pass ? "pass" : (c.samples == 0 ? "FAIL (no samples)" : fmt::format("FAIL ({} outside)", c.outside)));
  }
  // An fdmkit run has some 90 columns: the first few here, all of them in --json.
  const auto some = [](const std::vector<std::string>& v) {
    std::vector<std::string> head(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(v.size(), 10)));
    return fmt::format("{}{}", fmt::join(head, ", "), v.size() > head.size() ? ", ..." : "");
  };
  if (!r.run_unpaired.empty())
    fmt::print("  not compared, {} run columns: {}\n", r.run_unpaired.size(), some(r.run_unpaired));
  if (!r.reference_unpaired.empty())
    fmt::print("  not compared, {} reference columns: {}\n", r.reference_unpaired.size(), some(r.reference_unpaired));
  if (!r.tolerances_unused.empty())
    fmt::print("  tolerances for channels not compared: {}\n", fmt::join(r.tolerances_unused, ", "));
  fmt::print("verdict: {} ({} of {} channels in band)\n", r.pass ? "pass" : "FAIL",
             static_cast<int>(r.channels.size()) - r.failed(), r.channels.size());
}

void run(const Args& a) {
  CompareOptions opt;
  if (!a.map.empty()) opt.map = read_compare_map(a.map);
  if (!a.tolerances.empty()) opt.tolerances = read_tolerances(a.tolerances);
  if (!a.window.empty()) parse_window(a.window, opt);
  opt.channels = split(a.channels);
  opt.keep_series = !a.plot.empty();
  const CompareResult r = compare_files(a.run, a.reference, opt);
  if (a.json) print_json(compare_json(r));
  else print_report(r);
  if (!a.plot.empty()) {
    run_python_module_on_json("fdmkit.compare_plot", compare_json(r, true).dump(), {}, {"--out", a.plot});
    if (!a.json) fmt::print("plot written to {}\n", a.plot);
  }
  if (!r.pass) {
    std::vector<std::string> failed;
    for (const auto& c : r.channels)
      if (!c.pass) failed.push_back(c.channel);
    throw RunError(fmt::format("compare: {} of {} channels out of band: {}", failed.size(), r.channels.size(),
                               fmt::join(failed, ", ")));
  }
}

const RegisterCommand reg{"compare", [](CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* sub = app.add_subcommand("compare", "Compare a run's CSV with a reference channel by channel, within tolerance bands");
  sub->add_option("run", a->run, "Run CSV (fdmkit run, or any CSV with a time column)")->required();
  sub->add_option("reference", a->reference, "Reference CSV (fdmkit, JSBSim output, NESC check case, flight test)")->required();
  sub->add_option("--map", a->map, "Map file (TOML) pairing columns the built-in names do not (docs/compare.md)")
      ->check(CLI::ExistingFile);
  sub->add_option("--tolerances", a->tolerances, "Tolerance file (TOML): abs, rel, time_shift_s per channel")
      ->check(CLI::ExistingFile);
  sub->add_option("--window-s", a->window, "Compare only inside A,B seconds");
  sub->add_option("--channels", a->channels, "Compare only these channels (comma-separated)");
  sub->add_option("--plot", a->plot, "Write both runs per channel with the band to this PNG (matplotlib)");
  sub->add_flag("--json", a->json, "Print one JSON object");
  sub->callback([a] { run(*a); });
}};

}  // namespace
}  // namespace fdmkit::cli

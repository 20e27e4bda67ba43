// fdmkit montecarlo CAMPAIGN.toml [--workers N] [--scheduler ADDRESS] [--out DIR]: a dispersed
// campaign on Dask, run by python/fdmkit/montecarlo.py with the native module of this build.
#include <memory>

#include "cli_util.hpp"
#include "command_registry.hpp"
#include "file_kind_check.hpp"
#include "python_module.hpp"

namespace fdmkit::cli {
namespace {

struct McArgs {
  std::string campaign, scheduler, out;
  int workers = 0, runs = 0, chunk_size = 0;
  long long seed = -1;
  bool no_plots = false, json = false;
};

const RegisterCommand reg{"montecarlo", [](CLI::App& app) {
  auto a = std::make_shared<McArgs>();
  auto* sub = app.add_subcommand("montecarlo", "Run a Monte Carlo campaign on Dask (table, statistics, plots)");
  sub->add_option("campaign", a->campaign, "Campaign file (TOML)")
      ->required()
      ->check(CLI::ExistingFile)
      ->check(file_of_kind({FileKind::Campaign}, "montecarlo"));
  sub->add_option("--workers", a->workers, "Local worker processes (default: every core)")->check(positive());
  sub->add_option("--scheduler", a->scheduler, "Address of a running Dask scheduler, e.g. tcp://host:8786");
  sub->add_option("--out", a->out, "Output directory (default: the campaign's output.dir, else out/<campaign>)");
  sub->add_option("--runs", a->runs, "Override the number of runs")->check(positive());
  sub->add_option("--seed", a->seed, "Override the seed")->check(non_negative());
  sub->add_option("--chunk-size", a->chunk_size, "Runs per Dask task")->check(positive());
  sub->add_flag("--no-plots", a->no_plots, "Write the tables only");
  sub->add_flag("--json", a->json, "Print one JSON object");
  sub->callback([a] {
    std::vector<std::string> args = {a->campaign};
    if (a->workers > 0) args.insert(args.end(), {"--workers", std::to_string(a->workers)});
    if (!a->scheduler.empty()) args.insert(args.end(), {"--scheduler", a->scheduler});
    if (!a->out.empty()) args.insert(args.end(), {"--out", a->out});
    if (a->runs > 0) args.insert(args.end(), {"--runs", std::to_string(a->runs)});
    if (a->seed >= 0) args.insert(args.end(), {"--seed", std::to_string(a->seed)});
    if (a->chunk_size > 0) args.insert(args.end(), {"--chunk-size", std::to_string(a->chunk_size)});
    if (a->no_plots) args.push_back("--no-plots");
    if (a->json) args.push_back("--json");
    run_python_module("fdmkit.montecarlo", args, /*native_first=*/true);
  });
}};

}  // namespace
}  // namespace fdmkit::cli

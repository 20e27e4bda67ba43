// `fdmkit view RUN.csv [RUN2.csv ...] [--port 8765] [--host 127.0.0.1]`: serves a page that shows
// the runs in the browser (3-D track and attitude, time slider, readout, plots, sidecar summary).
// Built only where cpp-httplib is installed (CMakeLists.txt); docs/view.md.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include <fmt/format.h>
#include <httplib.h>
#include <pthread.h>

#include "../cli_util.hpp"
#include "../command_registry.hpp"
#include "fdmkit/io/error.hpp"
#include "view_runs.hpp"
#include "view_server.hpp"

namespace fdmkit::cli {
namespace {

struct ViewArgs {
  std::vector<std::string> csvs;
  int port = 8765;
  std::string host = "127.0.0.1";
};

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

void serve(const ViewArgs& a) {
  std::vector<view::ViewRun> runs;
  for (const auto& path : a.csvs) {
    runs.push_back(view::load_run(path));
    const auto& r = runs.back();
    if (!r.error.empty()) std::cerr << "fdmkit view: error: " << r.error << " (the page shows it too)\n";
    else
      std::cout << fmt::format("fdmkit view: {}: {} rows, {} columns{}\n", path, r.table.rows(),
                               r.table.names.size(), r.sidecar.empty() ? ", no sidecar" : "");
  }
  if (!is_loopback(a.host))
    std::cerr << "fdmkit view: warning: serving on " << a.host
              << ": anyone who can reach this address can read these runs\n";
  const auto assets = view::load_assets(view::web_dir());

  // SIGINT and SIGTERM end the server cleanly: one thread waits for them (blocked everywhere else,
  // the server's threads included, since they inherit this mask).
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  httplib::Server server;
  view::install_routes(server, assets, runs);
  const int port = a.port == 0 ? server.bind_to_any_port(a.host) : (server.bind_to_port(a.host, a.port) ? a.port : -1);
  if (port < 0)
    throw RunError(fmt::format("view: cannot listen on {}:{} (in use, or not an address of this machine)", a.host,
                               a.port));
  const std::string host = a.host.find(':') != std::string::npos ? "[" + a.host + "]" : a.host;
  std::cout << fmt::format("fdmkit view: serving {} run(s) at http://{}:{}/ (Ctrl-C stops)", runs.size(), host,
                           port)
            << std::endl;
  // stop() is a no-op until listen_after_bind has started, so the waiter asks until it ends.
  std::atomic<bool> done{false};
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    while (!done.load()) {
      server.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  server.listen_after_bind();
  done.store(true);
  pthread_kill(waiter.native_handle(), SIGTERM);  // wakes the waiter if no signal came
  waiter.join();
}

const RegisterCommand reg{"view", [](CLI::App& app) {
  auto a = std::make_shared<ViewArgs>();
  auto* sub = app.add_subcommand("view", "Show runs in the browser: 3-D track and attitude, time slider, plots");
  sub->add_option("csv", a->csvs, "Run CSVs (fdmkit run); several are overlaid")->required()->check(CLI::ExistingFile);
  sub->add_option("--port", a->port, "TCP port (0: any free one, printed)")->check(number_in(0, 65535));
  sub->add_option("--host", a->host, "Address to listen on (other than 127.0.0.1: a warning)");
  sub->callback([a] { serve(*a); });
}};

}  // namespace
}  // namespace fdmkit::cli

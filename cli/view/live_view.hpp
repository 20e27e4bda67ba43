#pragma once
// `fdmkit run SCENARIO --realtime --view HOST:PORT`: the page of `fdmkit view` served while the
// run flies, with a server-sent event stream of its frames and a POST route for commands and
// controls, which the loop applies through the same path as UDP control datagrams. docs/view.md.
#include <string>

#include <nlohmann/json.hpp>

#include "fdmkit/run/realtime_run.hpp"

namespace fdmkit::cli::view {

// "HOST:PORT", port 0..65535 (0: any free port, printed). Throws ModelError naming `flag`.
std::pair<std::string, int> parse_view_address(const std::string& text, const std::string& flag);

// Serves the live view at `address` while run_realtime flies the scenario; stops serving when the
// run ends (the pages get a last frame saying so). `about` is what GET /api/live answers besides
// the frame's names (scenario, aircraft, ...).
RealtimeSummary run_with_view(const Scenario& scenario, RealtimeOptions options, const std::string& address,
                              nlohmann::json about);

}  // namespace fdmkit::cli::view

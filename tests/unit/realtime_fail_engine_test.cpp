// The UDP control's `cmd=fail_engine engine=N` in the real-time loop (docs/udp-control.md): run in
// lock-step (each datagram releases one frame, so no wall-clock dependence), the datagram latches
// engine_out in the engine's sub-state (the CSV's engine_0_failure column turns 3 and the piston
// engine's shaft power 0), and an engine the aircraft does not have is refused and counted.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <future>
#include <string>

#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/udp_socket.hpp"
#include "fdmkit/run/realtime_run.hpp"
#include "support/bundled_files.hpp"
#include "support/csv_table.hpp"

namespace fdmkit {
namespace {

bool send_text(io::UdpSender& tx, const std::string& s) {
  return tx.send(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

TEST(RealtimeFailEngine, DatagramLatchesEngineOut) {
  testing::TempDir dir("rt_fail_engine");
  const std::string data = testing::source_dir() + "/tests/data/";
  Scenario s = load_scenario(data + "piston_step.toml");
  s.duration = 0.5;
  s.output.file = dir.file("run.csv");
  s.output.rate_hz = 500.0;
  s.output.columns = {"time_s", "engine_0_failure", "engine_0_shaft_power_w"};
  std::uint16_t port = 0;
  {
    io::UdpReceiver probe(0);  // an ephemeral port that is free now
    port = probe.port();
  }
  RealtimeOptions opt;
  opt.frame_rate_hz = 50.0;  // 10 steps of 2 ms per frame
  opt.control_port = port;
  opt.lockstep = true;
  opt.lockstep_timeout_s = 5.0;
  auto run = std::async(std::launch::async, [&] { return run_realtime(s, opt); });
  io::UdpSender tx("127.0.0.1", port);
  // Frames until the engine has run a while (datagrams sent before the loop binds are lost; keep
  // sending heartbeats until frames advance), then the failure, then more frames to the end.
  for (int i = 0; i < 10 && run.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready; ++i)
    send_text(tx, "fdmkit1\n");
  send_text(tx, "fdmkit1 cmd=fail_engine engine=7\n");
  send_text(tx, "fdmkit1 cmd=fail_engine engine=0\n");
  while (run.wait_for(std::chrono::milliseconds(5)) != std::future_status::ready) send_text(tx, "fdmkit1\n");
  const RealtimeSummary r = run.get();
  EXPECT_FALSE(r.lockstep_timed_out);
  EXPECT_EQ(r.unsupported_commands, 1u);
  const testing::CsvTable t = testing::read_csv(s.output.file);
  const auto failure = t.values("engine_0_failure"), power = t.values("engine_0_shaft_power_w");
  ASSERT_GT(failure.size(), 10u);
  EXPECT_EQ(failure.front(), 0.0);
  EXPECT_GT(power.front(), 0.0);
  EXPECT_EQ(failure.back(), 3.0);
  EXPECT_EQ(power.back(), 0.0);
}

}  // namespace
}  // namespace fdmkit

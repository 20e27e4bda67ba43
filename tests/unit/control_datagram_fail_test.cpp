// The UDP control's cmd=fail (docs/udp-control.md): each malfunction kind with exactly its
// parameters is accepted and lands in ControlMessage::malfunction; a missing, foreign or
// out-of-range parameter, or an unknown kind or surface, is refused whole. Then the real-time
// loop in lock-step: cmd=fail kind=fire turns engine_0_fire on in the CSV, and a surge on the
// piston engine (not a turbofan) is refused and counted.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <string>

#include "fdmkit/io/control_datagram.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/udp_socket.hpp"
#include "fdmkit/run/realtime_run.hpp"
#include "support/bundled_files.hpp"
#include "support/csv_table.hpp"

namespace fdmkit::io {
namespace {

ControlParseResult parse(const std::string& s, ControlMessage& m) {
  return parse_control_datagram(reinterpret_cast<const std::uint8_t*>(s.data()), s.size(), m);
}

TEST(ControlDatagramFail, EachKindWithItsParameters) {
  ControlMessage m;
  ASSERT_TRUE(parse("fdmkit1 cmd=fail kind=surge engine=1 thrust_loss_fraction=0.6 recovery_time_s=3\n", m).ok());
  EXPECT_EQ(m.command, ControlCommand::Fail);
  EXPECT_EQ(m.malfunction.what, FailureKind::Surge);
  EXPECT_EQ(m.malfunction.engine, 1);
  EXPECT_EQ(m.malfunction.thrust_loss_fraction, 0.6);
  EXPECT_EQ(m.malfunction.recovery_time_s, 3.0);
  EXPECT_EQ(m.engine, -1);  // fail_engine's field stays unset
  ASSERT_TRUE(parse("fdmkit1 cmd=fail kind=control_jam surface=rudder position_rad=-0.1\n", m).ok());
  EXPECT_EQ(m.malfunction.what, FailureKind::ControlJam);
  EXPECT_EQ(m.malfunction.surface, static_cast<int>(Control::Rudder));
  EXPECT_EQ(*m.malfunction.position_rad, -0.1);
  ASSERT_TRUE(parse("fdmkit1 cmd=fail kind=control_jam surface=elevator\n", m).ok());
  EXPECT_FALSE(m.malfunction.position_rad);
  ASSERT_TRUE(parse("fdmkit1 cmd=fail kind=actuator_runaway surface=flap runaway_rate_radps=-0.2\n", m).ok());
  EXPECT_EQ(m.malfunction.runaway_rate_radps, -0.2);
  ASSERT_TRUE(parse("fdmkit1 cmd=fail kind=hydraulic_loss rate_limit_fraction=0\n", m).ok());
  EXPECT_EQ(m.malfunction.rate_limit_fraction, 0.0);
  ASSERT_TRUE(parse("fdmkit1 cmd=fail kind=bird_strike drag_coefficient_increase=0.01\n", m).ok());
  EXPECT_EQ(m.malfunction.engine, -1);
  ASSERT_TRUE(parse("fdmkit1 cmd=fail kind=bird_strike engine=0 thrust_loss_fraction=1\n", m).ok());
  for (const char* k : {"engine_out", "flameout", "stuck_throttle", "fire", "fire_handle", "feather", "governor_failure"}) {
    ASSERT_TRUE(parse(std::string("fdmkit1 cmd=fail engine=2 kind=") + k + "\n", m).ok()) << k;
    EXPECT_EQ(failure_kind_name(m.malfunction.what), k);
    EXPECT_EQ(m.malfunction.engine, 2);
  }
}

TEST(ControlDatagramFail, BadParametersAreRefusedWhole) {
  const struct {
    const char* text;
    ControlParseError want;
  } cases[] = {
      {"fdmkit1 cmd=fail\n", ControlParseError::MissingArgument},
      {"fdmkit1 cmd=fail kind=surge engine=0 thrust_loss_fraction=0.5\n", ControlParseError::MissingArgument},
      {"fdmkit1 cmd=fail kind=fire\n", ControlParseError::MissingArgument},
      {"fdmkit1 cmd=fail kind=control_jam\n", ControlParseError::MissingArgument},
      {"fdmkit1 cmd=fail kind=fire engine=0 thrust_loss_fraction=0.5\n", ControlParseError::UnexpectedArgument},
      {"fdmkit1 cmd=fail kind=hydraulic_loss rate_limit_fraction=0.5 engine=0\n", ControlParseError::UnexpectedArgument},
      {"fdmkit1 cmd=pause kind=fire\n", ControlParseError::UnexpectedArgument},
      {"fdmkit1 surface=elevator\n", ControlParseError::UnexpectedArgument},
      {"fdmkit1 cmd=fail kind=on_fire engine=0\n", ControlParseError::UnknownName},
      {"fdmkit1 cmd=fail kind=control_jam surface=canard\n", ControlParseError::UnknownName},
      {"fdmkit1 cmd=fail kind=hydraulic_loss rate_limit_fraction=1.5\n", ControlParseError::OutOfRange},
      {"fdmkit1 cmd=fail kind=surge engine=0 thrust_loss_fraction=0.5 recovery_time_s=0\n", ControlParseError::OutOfRange},
      {"fdmkit1 cmd=fail kind=actuator_runaway surface=rudder runaway_rate_radps=0\n", ControlParseError::OutOfRange},
      {"fdmkit1 cmd=fail kind=actuator_runaway surface=rudder runaway_rate_radps=11\n", ControlParseError::OutOfRange},
      {"fdmkit1 cmd=fail kind=control_jam surface=rudder position_rad=nan\n", ControlParseError::NonFinite},
      {"fdmkit1 cmd=fail kind=fire engine=0 kind=fire\n", ControlParseError::DuplicateKey},
  };
  for (const auto& c : cases) {
    ControlMessage m;
    m.engine = 42;
    const auto r = parse(c.text, m);
    EXPECT_EQ(r.error, c.want) << "'" << c.text << "' gave " << to_string(r.error);
    EXPECT_EQ(m.engine, 42) << c.text;
    EXPECT_EQ(m.command, ControlCommand::None) << c.text;
  }
}

bool send_text(UdpSender& tx, const std::string& s) {
  return tx.send(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

TEST(ControlDatagramFail, RealtimeLoopLatchesTheFire) {
  testing::TempDir dir("rt_fail");
  Scenario s = load_scenario(testing::source_dir() + "/tests/data/piston_step.toml");
  s.duration = 0.5;
  s.output.file = dir.file("run.csv");
  s.output.rate_hz = 500.0;
  s.output.columns = {"time_s", "engine_0_fire", "engine_0_failure"};
  std::uint16_t port = 0;
  {
    UdpReceiver probe(0);
    port = probe.port();
  }
  RealtimeOptions opt;
  opt.frame_rate_hz = 50.0;
  opt.control_port = port;
  opt.lockstep = true;
  opt.lockstep_timeout_s = 5.0;
  auto run = std::async(std::launch::async, [&] { return run_realtime(s, opt); });
  UdpSender tx("127.0.0.1", port);
  for (int i = 0; i < 10 && run.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready; ++i)
    send_text(tx, "fdmkit1\n");
  send_text(tx, "fdmkit1 cmd=fail kind=surge engine=0 thrust_loss_fraction=0.5 recovery_time_s=1\n");
  send_text(tx, "fdmkit1 cmd=fail kind=fire engine=0\n");
  while (run.wait_for(std::chrono::milliseconds(5)) != std::future_status::ready) send_text(tx, "fdmkit1\n");
  const RealtimeSummary r = run.get();
  EXPECT_FALSE(r.lockstep_timed_out);
  EXPECT_EQ(r.unsupported_commands, 1u);  // the surge: a piston engine has no compressor
  const testing::CsvTable t = testing::read_csv(s.output.file);
  const auto fire = t.values("engine_0_fire"), failure = t.values("engine_0_failure");
  ASSERT_GT(fire.size(), 10u);
  EXPECT_EQ(fire.front(), 0.0);
  EXPECT_EQ(fire.back(), 1.0);
  EXPECT_EQ(failure.back(), 0.0);  // a fire alone does not stop the engine
}

}  // namespace
}  // namespace fdmkit::io

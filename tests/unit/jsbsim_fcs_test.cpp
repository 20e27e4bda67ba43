// JSBSim <channel> components through the reader and jsbsim_sample: small inline aircraft whose
// FCS chains components, checked against sequences computed by hand from JSBSim's definitions
// (FGGain, FGLagFilter's Tustin recurrence, FGActuator's rate limit, FGSwitch, FGSummer, FGPID),
// the reference aircraft's FCSs translated whole, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "fdmkit/dynamics/jsbsim_eval.hpp"
#include "fdmkit/dynamics/substates.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/jsbsim_aircraft.hpp"

namespace fdmkit {
namespace {

namespace fs = std::filesystem;

std::string write_aircraft(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / "fdmkit_jsbsim_fcs" / name;
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".xml");
  std::ofstream out(p);
  out << "<?xml version=\"1.0\"?>\n<fdm_config name=\"" << name << "\" version=\"2.0\">\n"
      << "  <metrics>\n    <wingarea unit=\"FT2\"> 100 </wingarea>\n    <wingspan unit=\"FT\"> 20 </wingspan>\n"
      << "    <chord unit=\"FT\"> 5 </chord>\n"
      << "    <location name=\"AERORP\" unit=\"IN\"> <x> 12 </x> <y> 0 </y> <z> 0 </z> </location>\n  </metrics>\n"
      << "  <mass_balance>\n    <ixx unit=\"SLUG*FT2\"> 100 </ixx>\n    <iyy unit=\"SLUG*FT2\"> 200 </iyy>\n"
      << "    <izz unit=\"SLUG*FT2\"> 250 </izz>\n    <emptywt unit=\"LBS\"> 1000 </emptywt>\n"
      << "    <location name=\"CG\" unit=\"IN\"> <x> 24 </x> <y> 0 </y> <z> -6 </z> </location>\n  </mass_balance>\n"
      << body << "</fdm_config>\n";
  return p.string();
}

// Runs frames of an aircraft's FCS through jsbsim_sample on a held state 1000 m above the equator.
struct Frames {
  AircraftModelPtr model;
  State x;
  Environment env;
  Workspace ws;
  int step = 0;
  Frames(const std::string& path, double dt) : model(load(path, dt)), x(model->layout), ws(*model) {
    initialize_substates(*model, x);
    x.r_I() = Vec3(6378137.0 + 1000.0, 0.0, 0.0);
    x.set_q_IB(Eigen::Quaterniond::Identity());
    ws.scratch.size_for(*model);
  }
  static AircraftModelPtr load(const std::string& path, double dt) {
    JsbsimLoadOptions o;
    o.dt_s = dt;
    return load_jsbsim_aircraft(path, o).model;
  }
  double& at(const std::string& p) {
    const int s = model->jsbsim->slot_of(p);
    EXPECT_GE(s, 0) << p;
    return x.d[static_cast<std::size_t>(model->layout.jsbsim_properties + std::max(s, 0))];
  }
  void frame() {
    jsbsim_sample(*model, env, Controls{}, step * model->jsbsim->fcs->prepared_dt, ws, x);
    ++step;
  }
};

TEST(JsbsimFcs, GainIntoLagIntoRateLimitedActuator) {
  const std::string p = write_aircraft("chain", R"(  <flight_control name="test">
    <channel name="Pitch">
      <pure_gain name="Elevator Gain">
        <input> fcs/elevator-cmd-norm </input>
        <gain> 2.0 </gain>
      </pure_gain>
      <lag_filter name="elevator lag">
        <input> fcs/elevator-gain </input>
        <c1> 10 </c1>
      </lag_filter>
      <actuator name="elevator actuator">
        <input> fcs/elevator-lag </input>
        <rate_limit> 0.5 </rate_limit>
        <clipto> <min> -0.3 </min> <max> 0.3 </max> </clipto>
        <output> fcs/elevator-pos-rad </output>
      </actuator>
    </channel>
  </flight_control>
)");
  const double dt = 0.01;
  Frames fr(p, dt);
  ASSERT_TRUE(fr.model->jsbsim->fcs);
  EXPECT_EQ(fr.model->jsbsim->fcs->components.size(), 3u);
  // Hand computation. Gain: 2 u. Lag c1/(s + c1) by Tustin: y_k = ca (x_k + x_{k-1}) + cb y_{k-1},
  // ca = c1 dt/(2 + c1 dt), cb = (2 - c1 dt)/(2 + c1 dt); its first frame outputs 0 and remembers
  // a zero input (the library's reset). Actuator: the first frame passes its input; then at most
  // 0.5 rad/s, i.e. 0.005 per frame; clipped to [-0.3, 0.3].
  const double c1 = 10.0, ca = c1 * dt / (2 + c1 * dt), cb = (2 - c1 * dt) / (2 + c1 * dt);
  const double u = 0.2;
  double lag = 0.0, lag_in = 0.0, act = 0.0;
  for (int k = 0; k < 200; ++k) {
    fr.at("fcs/elevator-cmd-norm") = u;
    fr.frame();
    const double g = 2 * u;
    if (k == 0) {
      lag = 0.0;
      lag_in = 0.0;
      act = lag;
    } else {
      lag = ca * (g + lag_in) + cb * lag;
      lag_in = g;
      act = std::clamp(lag, act - 0.5 * dt, act + 0.5 * dt);
    }
    const double out = std::clamp(act, -0.3, 0.3);
    ASSERT_NEAR(fr.at("fcs/elevator-gain"), g, 1e-15) << k;
    ASSERT_NEAR(fr.at("fcs/elevator-lag"), lag, 1e-12) << k;
    ASSERT_NEAR(fr.at("fcs/elevator-actuator"), out, 1e-12) << k;
    ASSERT_NEAR(fr.at("fcs/elevator-pos-rad"), out, 1e-12) << k;
  }
  // Rate limited for 0.3 / 0.005 = 60 frames, then clipped at 0.3 (the lag tends to 0.4).
  EXPECT_NEAR(fr.at("fcs/elevator-pos-rad"), 0.3, 1e-12);
  EXPECT_EQ(fr.at("fcs/elevator-actuator/saturated"), 1.0);
}

TEST(JsbsimFcs, SwitchSummerFunctionAndNegatedInputsInFileOrder) {
  const std::string p = write_aircraft("logic", R"(  <system name="logic">
    <property value="0"> ap/mode </property>
    <property value="3"> ap/x </property>
    <channel name="Logic">
      <summer name="ap/sum">
        <input> ap/x </input>
        <input> -ap/mode </input>
        <bias> 0.5 </bias>
        <clipto> <min> -ap/x </min> <max> 10 </max> </clipto>
      </summer>
      <switch name="ap/sw">
        <default value="-ap/x"/>
        <test logic="AND" value="1.5">
          ap/mode == 1
          ap/x gt 2
        </test>
        <test logic="OR" value="ap/sum">
          ap/mode ge 5
          <test logic="AND">
            ap/mode lt 0
            ap/x != 0
          </test>
        </test>
      </switch>
      <fcs_function name="ap/twice">
        <function> <product> <property> ap/sw </property> <value> 2 </value> </product> </function>
      </fcs_function>
    </channel>
  </system>
)");
  Frames fr(p, 0.01);
  struct Case { double mode, x; double sum, sw; };
  // sum = clip(x - mode + 0.5, -x, 10); sw: mode == 1 and x > 2 -> 1.5; mode >= 5 or (mode < 0
  // and x != 0) -> sum; else -x.
  const Case cases[] = {{0, 3, 3.5, -3}, {1, 3, 2.5, 1.5}, {1, 2, 1.5, -2}, {6, 3, -2.5, -2.5},
                        {-1, 3, 4.5, 4.5}, {-1, 0, 1.5, -0.0}, {-20, 1, 10, 10}};
  for (const Case& c : cases) {
    fr.at("ap/mode") = c.mode;
    fr.at("ap/x") = c.x;
    fr.frame();
    EXPECT_DOUBLE_EQ(fr.at("ap/sum"), c.sum) << c.mode << " " << c.x;
    EXPECT_DOUBLE_EQ(fr.at("ap/sw"), c.sw) << c.mode << " " << c.x;
    EXPECT_DOUBLE_EQ(fr.at("ap/twice"), 2 * c.sw) << c.mode << " " << c.x;
  }
}

TEST(JsbsimFcs, PidAndExecrateChannel) {
  // A pid (kp 2, ki 4 rect, kd 0) in a channel of execrate 2: it runs every other frame with a
  // frame time of 2 dt, so its integral grows by ki 2 dt e per run.
  const std::string p = write_aircraft("pid", R"(  <system name="pid">
    <property value="1"> ap/err </property>
    <channel name="Slow" execrate="2">
      <pid name="ap/pid">
        <input> ap/err </input>
        <kp> 2 </kp>
        <ki type="rect"> 4 </ki>
      </pid>
    </channel>
  </system>
)");
  const double dt = 0.01;
  Frames fr(p, dt);
  EXPECT_EQ(fr.model->jsbsim->fcs->channels.at(0).exec_rate, 2);
  // Between runs the output holds (0 before the first); after n runs it is 2 e + n 4 (2 dt) e
  // (rect: each run adds ki * (2 dt) * e). The runs alternate with the frames.
  int runs = 0;
  std::vector<int> ran;
  double last = 0.0;
  for (int k = 0; k < 10; ++k) {
    fr.frame();
    const double seen = fr.at("ap/pid");
    if (seen != last) {
      ++runs;
      ran.push_back(k);
    }
    last = seen;
    if (runs > 0) EXPECT_NEAR(seen, 2.0 + runs * 4.0 * 2 * dt, 1e-12) << k;
  }
  ASSERT_EQ(runs, 5);
  for (std::size_t i = 1; i < ran.size(); ++i) EXPECT_EQ(ran[i] - ran[i - 1], 2);
}

TEST(JsbsimFcs, ReferenceAircraftTranslateEveryComponent) {
  const std::string root = std::string(FDMKIT_REFERENCE_DIR) + "/jsbsim/root";
  for (const char* ac : {"c172x", "f16", "737", "B747"}) {
    const std::string path = root + "/aircraft/" + ac + "/" + ac + ".xml";
    if (!fs::exists(path)) GTEST_SKIP() << "no JSBSim reference files at " << root;
    JsbsimLoadOptions o;
    o.allow_unsupported = true;  // propulsion
    JsbsimAircraft a;
    try {
      a = load_jsbsim_aircraft(path, o);
    } catch (const ModelError& e) {  // propulsion's own properties (tank contents...) are not there yet
      if (std::string(e.what()).find("'propulsion/") == std::string::npos) throw;
      std::printf("skipped %s: %s\n", ac, e.what());
      continue;
    }
    ASSERT_TRUE(a.model->jsbsim->fcs) << ac;
    EXPECT_GT(a.model->jsbsim->fcs->components.size(), 10u) << ac;
    // No notice from the FCS: every component and each of its elements is translated.
    for (const std::string& n : a.notices)
      for (const char* fcs : {"flight-control", "<channel>", "unknown element of", "trigger", "fdmkit does not provide"})
        EXPECT_EQ(n.find(fcs), std::string::npos) << ac << ": " << n;
  }
}

void expect_error(const std::string& path, const std::string& fragment, int line) {
  try {
    load_jsbsim_aircraft(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << e.what();
  }
}

TEST(JsbsimFcsErrors, UnknownComponentMissingInputAndUnwrittenProperty) {
  expect_error(write_aircraft("bad_kind", "  <system name=\"s\">\n    <channel name=\"c\">\n      <flux_capacitor name=\"x\"/>\n"
                                          "    </channel>\n  </system>\n"),
               "unknown flight-control component <flux_capacitor>", 18);
  expect_error(write_aircraft("no_input", "  <system name=\"s\">\n    <channel name=\"c\">\n      <lag_filter name=\"x\">\n"
                                          "        <c1> 1 </c1>\n      </lag_filter>\n    </channel>\n  </system>\n"),
               "needs an <input>", 18);
  expect_error(write_aircraft("unwritten", "  <system name=\"s\">\n    <channel name=\"c\">\n      <pure_gain name=\"x\">\n"
                                           "        <input> ap/nothing-writes-this </input>\n      </pure_gain>\n    </channel>\n  </system>\n"),
               "ap/nothing-writes-this", 19);
}

}  // namespace
}  // namespace fdmkit

namespace fdmkit {
namespace {

// A loop in the FCS (A reads B, B reads A) is not an error in JSBSim: components run in file order,
// so A sees B's value of the previous frame. From 0: A_n = B_(n-1) + 1 and B_n = 2 A_n, so
// A_n = 2 A_(n-1) + 1 = 2^n - 1 and B_n = 2^(n+1) - 2.
TEST(JsbsimFcs, ALoopReadsThePreviousFramesValueAsJsbsimDoes) {
  const std::string p = write_aircraft("loop", R"(  <system name="loop">
    <property value="0"> test/b </property>
    <channel name="loop">
      <fcs_function name="test/a">
        <function> <sum> <property> test/b </property> <value> 1 </value> </sum> </function>
      </fcs_function>
      <pure_gain name="test/b">
        <input> test/a </input>
        <gain> 2 </gain>
      </pure_gain>
    </channel>
  </system>
)");
  Frames f(p, 0.01);
  for (int n = 1; n <= 6; ++n) {
    f.frame();
    EXPECT_DOUBLE_EQ(f.at("test/a"), std::pow(2.0, n) - 1.0) << "frame " << n;
    EXPECT_DOUBLE_EQ(f.at("test/b"), std::pow(2.0, n + 1) - 2.0) << "frame " << n;
  }
}

}  // namespace
}  // namespace fdmkit

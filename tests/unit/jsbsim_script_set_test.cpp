// A JSBSim script's <set> with a <function>: computed when its event fires, and every frame while a
// continuous event holds (FGScript's rules), checked against the function's closed form; a
// property fdmkit fixes for the run (atmosphere/delta-T) stops the run when set to anything but 0.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "fdmkit/io/error.hpp"
#include "fdmkit/io/jsbsim_script_reader.hpp"
#include "fdmkit/run/jsbsim_script_run.hpp"
#include "support/csv_table.hpp"

namespace fdmkit {
namespace {

namespace fs = std::filesystem;

// A JSBSim root with a 100 lb box (no aerodynamics) and one script whose <run> body is `run`.
std::string write_root(const std::string& name, const std::string& run, const std::string& init_extra = "") {
  const fs::path root = fs::temp_directory_path() / ("fdmkit_jsbsim_set_" + name);
  fs::create_directories(root / "aircraft" / "box");
  fs::create_directories(root / "scripts");
  std::ofstream(root / "aircraft" / "box" / "box.xml")
      << "<?xml version=\"1.0\"?>\n<fdm_config name=\"box\" version=\"2.0\">\n"
      << " <metrics> <wingarea unit=\"FT2\"> 10 </wingarea> <wingspan unit=\"FT\"> 5 </wingspan> <chord unit=\"FT\"> 2 </chord>\n"
      << "  <location name=\"AERORP\" unit=\"IN\"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location> </metrics>\n"
      << " <mass_balance> <ixx unit=\"SLUG*FT2\"> 10 </ixx> <iyy unit=\"SLUG*FT2\"> 10 </iyy> <izz unit=\"SLUG*FT2\"> 10 </izz>\n"
      << "  <emptywt unit=\"LBS\"> 100 </emptywt> <location name=\"CG\" unit=\"IN\"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>\n"
      << " </mass_balance>\n</fdm_config>\n";
  std::ofstream(root / "aircraft" / "box" / "init.xml")
      << "<?xml version=\"1.0\"?>\n<initialize name=\"init\"> <altitude unit=\"FT\"> 10000 </altitude> <vt> 100 </vt> "
      << init_extra << " </initialize>\n";
  const fs::path script = root / "scripts" / (name + ".xml");
  std::ofstream(script) << "<?xml version=\"1.0\"?>\n<runscript name=\"" << name << "\">\n <use aircraft=\"box\" initialize=\"init\"/>\n"
                        << " <run start=\"0\" end=\"2\" dt=\"0.01\">\n" << run << " </run>\n</runscript>\n";
  return script.string();
}

const char* kTime = "<property> simulation/sim-time-sec </property>";

TEST(JsbsimScriptSet, FunctionValuesFollowFgScriptsRules) {
  const std::string run = std::string(
      "  <property value=\"0\"> test/wave </property> <property value=\"0\"> test/once </property>\n"
      "  <event name=\"wave\" continuous=\"true\"> <condition> simulation/sim-time-sec ge 0.5 </condition>\n"
      "   <set name=\"test/wave\"> <function> <sin> <product> <difference> ") + kTime +
      " <value> 0.5 </value> </difference> <pi/> </product> </sin> </function> </set> </event>\n"
      "  <event name=\"once\"> <condition> simulation/sim-time-sec ge 1.0 </condition>\n"
      "   <set name=\"test/once\"> <function> <product> <value> 2 </value> " + kTime + " </product> </function> </set>\n"
      "   <set name=\"atmosphere/delta-T\" value=\"0\"/> </event>\n";
  JsbsimScriptOptions o;
  o.out_csv = (fs::temp_directory_path() / ("fdmkit_jsbsim_set_wave_" + std::to_string(::getpid()) + ".csv")).string();
  const JsbsimScript s = load_jsbsim_script(write_root("wave", run), o);
  JsbsimRunOptions ro;
  ro.quiet = true;
  ro.jsbsim_properties = {"test/wave", "test/once"};
  run_jsbsim_script(s, ro);
  const testing::CsvTable t = testing::read_csv(o.out_csv);
  const auto time = t.values("time_s"), wave = t.values("test/wave"), once = t.values("test/once");
  ASSERT_GT(time.size(), 15u);
  for (std::size_t i = 0; i < time.size(); ++i) {
    // Continuous: sin(pi (t - 0.5)) at every frame from 0.5 s on (0 before it fired).
    const double w = time[i] >= 0.5 - 1e-9 ? std::sin(M_PI * (time[i] - 0.5)) : 0.0;
    EXPECT_NEAR(wave[i], w, 1e-9) << "t = " << time[i];
    // Not continuous: computed once, when the event fired at t = 1.0 s, and then held.
    EXPECT_NEAR(once[i], time[i] >= 1.0 - 1e-9 ? 2.0 : 0.0, 1e-9) << "t = " << time[i];
  }
}

TEST(JsbsimScriptSet, AFixedPropertySetToAnotherValueStopsTheRunNamingTheLine) {
  const std::string run =
      "  <event name=\"hot day\"> <condition> simulation/sim-time-sec ge 0.2 </condition>\n"
      "   <set name=\"atmosphere/delta-T\" value=\"10\"/> </event>\n";
  const JsbsimScript s = load_jsbsim_script(write_root("hot", run));
  JsbsimRunOptions ro;
  ro.quiet = true;
  try {
    run_jsbsim_script(s, ro);
    FAIL() << "a non-zero delta-T was accepted";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("hot.xml:6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("atmosphere/delta-T"), std::string::npos) << e.what();
  }
}

TEST(JsbsimScriptSet, ASetWithBothAValueAndAFunctionIsRefused) {
  const std::string run = std::string("  <property value=\"0\"> test/x </property>\n"
      "  <event name=\"e\"> <condition> simulation/sim-time-sec ge 0.2 </condition>\n"
      "   <set name=\"test/x\" value=\"1\"> <function> ") + kTime + " </function> </set> </event>\n";
  EXPECT_THROW(load_jsbsim_script(write_root("both", run)), ModelError);
}

// A script's <set> of a property the aircraft lacks stops at the load, with the nearest name.
TEST(JsbsimScriptSet, AMisspeltPropertyIsRefusedWithTheNearestName) {
  const std::string run = std::string("  <property value=\"0\"> test/wave </property>\n"
      "  <event name=\"e\"> <condition> simulation/sim-time-sec ge 0.2 </condition>\n"
      "   <set name=\"test/wvae\" value=\"1\"/> </event>\n");
  const std::string path = write_root("misspelt", run);
  try {
    load_jsbsim_script(path);
    FAIL() << "a set of an unknown property was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 7) << e.what();
    EXPECT_NE(std::string(e.what()).find("no property 'test/wvae' in aircraft 'box'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'test/wave'?"), std::string::npos) << e.what();
  }
}

TEST(JsbsimScriptSet, AMissingAircraftNamesTheFileLooked) {
  const std::string path = write_root("noplane", "");
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("aircraft=\"box\""), 14, "aircraft=\"bxo\"");
  std::ofstream(path) << text;
  try {
    load_jsbsim_script(path);
    FAIL() << "a missing aircraft was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("aircraft file not found:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find((fs::path("aircraft") / "bxo" / "bxo.xml").string()), std::string::npos) << e.what();
  }
}

// A misspelt output property is refused even when no CSV is asked for (it was accepted silently).
TEST(JsbsimScriptSet, AMisspeltOutputPropertyIsRefusedWithoutACsvToo) {
  const JsbsimScript s = load_jsbsim_script(write_root("noout", "  <property value=\"0\"> test/wave </property>\n"));
  JsbsimRunOptions ro;
  ro.quiet = true;
  ro.jsbsim_properties = {"test/wvae"};
  try {
    run_jsbsim_script(s, ro);
    FAIL() << "a misspelt output property was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.key(), "jsbsim-properties");
    EXPECT_NE(std::string(e.what()).find("did you mean 'test/wave'?"), std::string::npos) << e.what();
  }
}

// atmosphere/psiw-rad and wind-mag-fps set by events act through FGWinds' setters: a direction set
// on a calm wind is lost (psiw back to 0), a speed on a calm wind blows towards north, a direction
// then turns the wind it has, a speed then scales it along psiw: the NED wind is (m cos psi,
// m sin psi, 0) with psi the direction it blows towards.
TEST(JsbsimScriptSet, WindByMagnitudeAndDirectionFollowsFgWindsSetters) {
  const std::string run =
      "  <event name=\"direction on calm\"> <condition> simulation/sim-time-sec ge 0.2 </condition>\n"
      "   <set name=\"atmosphere/psiw-rad\" value=\"1.0\"/> </event>\n"
      "  <event name=\"speed on calm\"> <condition> simulation/sim-time-sec ge 0.5 </condition>\n"
      "   <set name=\"atmosphere/wind-mag-fps\" value=\"20\"/> </event>\n"
      "  <event name=\"turn\"> <condition> simulation/sim-time-sec ge 1.0 </condition>\n"
      "   <set name=\"atmosphere/psiw-rad\" value=\"2.5\"/> </event>\n"
      "  <event name=\"scale\"> <condition> simulation/sim-time-sec ge 1.5 </condition>\n"
      "   <set name=\"atmosphere/wind-mag-fps\" value=\"10\"/> </event>\n";
  JsbsimScriptOptions o;
  o.out_csv = (fs::temp_directory_path() / ("fdmkit_jsbsim_set_wind_" + std::to_string(::getpid()) + ".csv")).string();
  const JsbsimScript s = load_jsbsim_script(write_root("wind", run), o);
  JsbsimRunOptions ro;
  ro.quiet = true;
  ro.jsbsim_properties = {"atmosphere/wind-north-fps", "atmosphere/wind-east-fps", "atmosphere/wind-down-fps",
                          "atmosphere/psiw-rad", "atmosphere/wind-mag-fps"};
  run_jsbsim_script(s, ro);
  const testing::CsvTable t = testing::read_csv(o.out_csv);
  const auto time = t.values("time_s"), n = t.values("atmosphere/wind-north-fps"), e = t.values("atmosphere/wind-east-fps");
  const auto d = t.values("atmosphere/wind-down-fps"), psi = t.values("atmosphere/psiw-rad"), mag = t.values("atmosphere/wind-mag-fps");
  ASSERT_GT(time.size(), 15u);
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double ti = time[i] + 1e-9;
    double wn = 0.0, we = 0.0, m = 0.0, p = 0.0;
    if (ti >= 1.5) m = 10.0, p = 2.5;
    else if (ti >= 1.0) m = 20.0, p = 2.5;
    else if (ti >= 0.5) m = 20.0, p = 0.0;
    wn = m * std::cos(p), we = m * std::sin(p);
    EXPECT_NEAR(n[i], wn, 1e-9) << "t = " << time[i];
    EXPECT_NEAR(e[i], we, 1e-9) << "t = " << time[i];
    EXPECT_EQ(d[i], 0.0);
    EXPECT_NEAR(mag[i], m, 1e-9) << "t = " << time[i];
    EXPECT_NEAR(psi[i], p, 1e-9) << "t = " << time[i];  // the calm wind's direction set at 0.2 s is lost
  }
}

}  // namespace
}  // namespace fdmkit

// The fdmkit command as a user meets it (run through popen): bad flags and bad files give a
// non-zero exit and a clear message; --json prints exactly one JSON object.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/bundled_files.hpp"
#include "support/cli_runner.hpp"
#include "support/reference.hpp"

namespace fdmkit {
namespace {

using Result = testing::CliResult;
// Runs `fdmkit ARGS` from the repository root, capturing stdout and stderr separately.
Result run_cli(const std::string& args) {
  return testing::run_fdmkit(args, testing::Stderr::Separate, testing::source_dir());
}

// Exactly one JSON object on stdout, nothing after it.
nlohmann::json one_object(const std::string& out) {
  nlohmann::json j = nlohmann::json::parse(out);  // throws on trailing garbage or a second object
  EXPECT_TRUE(j.is_object()) << out;
  return j;
}

TEST(Cli, UnknownFlagIsRefusedWithAClearMessage) {
  const Result r = run_cli("check aircraft/aerosonde.toml --no-such-flag");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "fdmkit: error: unknown option '--no-such-flag' for fdmkit check (see fdmkit check --help)\n");
  const Result top = run_cli("--no-such-flag");
  EXPECT_EQ(top.status, 2);
  EXPECT_EQ(top.err, "fdmkit: error: unknown option '--no-such-flag' (see fdmkit --help)\n");
}

// Before: "The following arguments were not expected: 5 --durration-s" and status 109.
TEST(Cli, AMisspeltFlagIsNamedWithTheFlagMeant) {
  const Result r = run_cli("run scenarios/aerosonde_cruise.toml --durration-s 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "fdmkit: error: unknown option '--durration-s' for fdmkit run; did you mean '--duration-s'? "
                   "(see fdmkit run --help)\n");
  const Result eq = run_cli("run scenarios/aerosonde_cruise.toml --Duration-s=5");
  EXPECT_EQ(eq.status, 2);
  EXPECT_NE(eq.err.find("unknown option '--Duration-s' for fdmkit run; did you mean '--duration-s'?"), std::string::npos)
      << eq.err;
  const Result sub = run_cli("perf stall aircraft/perf/jet_transport.toml --wieght-n 7e5");
  EXPECT_EQ(sub.status, 2);
  EXPECT_NE(sub.err.find("unknown option '--wieght-n' for fdmkit perf stall; did you mean '--weight-n'?"),
            std::string::npos)
      << sub.err;
  // A misspelt required flag: before, "--out is required", which hid the typo.
  const Result req = run_cli("import dave-ml aircraft/f16/aero.toml --otu x.toml");
  EXPECT_EQ(req.status, 2);
  EXPECT_EQ(req.err, "fdmkit: error: unknown option '--otu' for fdmkit import dave-ml; did you mean '--out'? "
                     "(see fdmkit import dave-ml --help)\n");
}

TEST(Cli, UnknownCommandNamesTheCommands) {
  const Result r = run_cli("fly");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown command 'fly'; the commands are: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run"), std::string::npos) << r.err;
  const Result near = run_cli("trmi scenarios/aerosonde_trim.toml");
  EXPECT_EQ(near.status, 2);
  EXPECT_NE(near.err.find("unknown command 'trmi'; did you mean 'trim'? The commands are: "), std::string::npos)
      << near.err;
}

// Before: "--duration-s: Value -5 not in range 0.000000 to 1797...(309 digits).000000", status 105.
TEST(Cli, AnOptionOutOfRangeSaysTheRangeAndTheValue) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"run scenarios/aerosonde_cruise.toml --duration-s -5", "--duration-s must be > 0 (got -5)"},
      {"run scenarios/aerosonde_cruise.toml --dt-s 0", "--dt-s must be > 0 (got 0)"},
      {"run scenarios/aerosonde_cruise.toml --realtime --time-scale -1", "--time-scale must be > 0 (got -1)"},
      {"run scenarios/aerosonde_cruise.toml --frame-rate-hz 0", "--frame-rate-hz must be > 0 (got 0)"},
      {"run scenarios/aerosonde_cruise.toml --control-port 70000", "--control-port must be in [0, 65535] (got 70000)"},
      {"atmosphere --alt-m 0 --sea-level-pressure-pa abc", "--sea-level-pressure-pa must be a number > 0 (got 'abc')"},
      {"montecarlo campaigns/sphere_impact.toml --runs 0", "--runs must be > 0 (got 0)"},
      {"montecarlo campaigns/sphere_impact.toml --workers -2", "--workers must be > 0 (got -2)"},
      {"montecarlo campaigns/sphere_impact.toml --seed -1", "--seed must be >= 0 (got -1)"},
      {"montecarlo campaigns/sphere_impact.toml --chunk-size 0", "--chunk-size must be > 0 (got 0)"},
      {"deadreckon README.md --interval-s 0", "--interval-s must be > 0 (got 0)"},
      {"import datcom x.out --out y.toml --case -1", "--case must be >= 0 (got -1)"},
  };
  for (const auto& c : cases) {
    const Result r = run_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.err, std::string("fdmkit: error: ") + c.message + "\n") << c.args;
  }
}

// Before: run said "key 'aircraft': missing required key (a string)", check "key 'mass': missing
// section [mass]".
TEST(Cli, AFileOfAnotherKindIsNamedWithTheCommandThatTakesIt) {
  const Result run = run_cli("run aircraft/aerosonde.toml");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "fdmkit: error: aircraft/aerosonde.toml: this is an aircraft file (it has [mass] and "
                     "[reference]), but fdmkit run takes a scenario file; give it to fdmkit check, stability or perf\n");
  const Result check = run_cli("check scenarios/aerosonde_cruise.toml");
  EXPECT_EQ(check.status, 2);
  EXPECT_EQ(check.err, "fdmkit: error: scenarios/aerosonde_cruise.toml: this is a scenario file (it has aircraft = "
                       "and [initial]), but fdmkit check takes an aircraft file; give it to fdmkit run, trim, "
                       "linearize or modes\n");
  const Result perf = run_cli("perf stall scenarios/perf/jet_climb.toml");
  EXPECT_EQ(perf.status, 2);
  EXPECT_NE(perf.err.find("this is a point-mass scenario file (it has parameters = and [simulation]), but fdmkit "
                          "perf stall takes a performance parameter file or an aircraft file; give it to fdmkit perf "
                          "simulate"),
            std::string::npos)
      << perf.err;
  for (const char* args : {"trim aircraft/navion.toml", "modes aircraft/navion.toml", "linearize aircraft/navion.toml",
                           "stability scenarios/navion_trim.toml --tas-mps 50", "montecarlo scenarios/sphere_launch.toml",
                           "perf simulate aircraft/perf/jet_transport.toml"}) {
    const Result r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(": this is "), std::string::npos) << args << ": " << r.err;
  }
}

// The exit statuses of docs/errors.md, each exactly: 0 success, 1 the analysis or run failed,
// 2 bad input (file or command line; CLI11's own 100-115 are not used). Status 3 (an internal
// error) has no input that reaches it.
TEST(Cli, ExitStatusesAreTheDocumentedOnes) {
  for (const char* ok : {"--help", "run --help", "perf stall --help", "--version", "check aircraft/aerosonde.toml"})
    EXPECT_EQ(run_cli(ok).status, 0) << ok;
  for (const char* bad : {"", "fly", "--no-such-flag", "run", "run no/such/scenario.toml",
                          "run scenarios/aerosonde_cruise.toml --duration-s", "run scenarios/aerosonde_cruise.toml a b",
                          "run scenarios/aerosonde_cruise.toml --duration-s x", "atmosphere --alt-m 90000",
                          "check aircraft/perf/jet_transport.toml", "plot no/such.csv --out x.png"})
    EXPECT_EQ(run_cli(bad).status, 2) << bad;
}

TEST(Cli, AFailedTrimExitsWithOne) {
  testing::TempDir dir("cli_trim_fails");
  const std::string s = dir.write("slow.toml", "aircraft = '" + testing::source_dir() + "/aircraft/aerosonde.toml'\n"
                                  "duration_s = 1.0\ndt_s = 0.01\n[environment]\nearth = 'flat'\n[initial]\n"
                                  "alt_msl_m = 0.0\n[trim]\ntas_mps = 8.0\n");
  const Result trim = run_cli("trim '" + s + "'");
  EXPECT_EQ(trim.status, 1) << trim.out << trim.err;
  const Result run = run_cli("run '" + s + "' --out '" + dir.file("o.csv") + "'");
  EXPECT_EQ(run.status, 1) << run.out << run.err;  // run starts from the trim, which fails
}

TEST(Cli, ARunThatGoesNonFiniteExitsWithOne) {
  testing::TempDir dir("cli_non_finite");
  // A drag coefficient of 1e300 is finite (valid input) but the drag overflows within a step.
  const std::string a = dir.write("a.toml", testing::replace_line(testing::read_text(testing::source_dir() +
                                                                                      "/aircraft/aerosonde.toml"),
                                                                  "CD0 =", "CD0 = 1e300"));
  const std::string s = dir.write("s.toml", "aircraft = '" + a + "'\nduration_s = 1.0\ndt_s = 0.01\n"
                                  "[environment]\nearth = 'flat'\n[initial]\nalt_msl_m = 100.0\ntas_mps = 22.0\n");
  const Result r = run_cli("run '" + s + "' --out '" + dir.file("o.csv") + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("non-finite"), std::string::npos) << r.err;
}

// US 1976 at 0 and 11000 m geometric: T = 288.15 K and, at the geopotential height
// 11000 * r0 / (r0 + 11000), T = 288.15 - 0.0065 * h (the standard's defining lapse rate).
TEST(Cli, AtmosphereJsonIsOneObject) {
  const Result r = run_cli("atmosphere --alt-m 0,11000 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = one_object(r.out);
  ASSERT_TRUE(j.contains("rows")) << r.out;
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_NEAR(j["rows"][0]["temperature_k"].get<double>(), 288.15, 1e-9);
  EXPECT_NEAR(j["rows"][0]["pressure_pa"].get<double>(), 101325.0, 1e-6);
  const double r0 = 6356766.0, h = 11000.0 * r0 / (r0 + 11000.0);
  EXPECT_NEAR(j["rows"][1]["temperature_k"].get<double>(), 288.15 - 0.0065 * h, 1e-9);
}

TEST(Cli, AtmosphereOutsideTheStandardFails) {
  const Result r = run_cli("atmosphere --alt-m 90000 --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--alt-m"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // no half-printed JSON
}

TEST(Cli, CheckAerosondeJson) {
  const Result r = run_cli("check aircraft/aerosonde.toml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = one_object(r.out);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["mass_kg"].get<double>(), 11.0);  // the file's values (Beard & McLain)
  EXPECT_EQ(j["span_m"].get<double>(), 2.8956);
  EXPECT_EQ(j["wing_area_m2"].get<double>(), 0.55);
}

// Occurrences of `needle` in a file's text.
int count_in_file(const std::string& path, const std::string& needle) {
  const std::string text = testing::read_text(path);
  int n = 0;
  for (auto p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

TEST(Cli, CheckOfADaveMLAircraftListsItsBlocks) {
  const Result r = run_cli("check aircraft/f16.toml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = one_object(r.out);
  ASSERT_TRUE(j.contains("daveml_blocks")) << r.out;
  const std::string dir = testing::source_dir() + "/aircraft/f16/";
  int seen = 0;
  for (const auto& b : j["daveml_blocks"]) {
    const std::string role = b["role"];
    const std::string file = role == "aero" ? "aero.toml" : "prop.toml";
    // The file itself is the oracle: its [[function]] tables and [[check_case]]s.
    EXPECT_EQ(b["tables"].get<int>(), count_in_file(dir + file, "[[function]]")) << role;
    EXPECT_EQ(b["check_cases"].get<int>(), count_in_file(dir + file, "[[check_case]]")) << role;
    ++seen;
  }
  EXPECT_EQ(seen, 2);
}

TEST(Cli, CheckOfABadAircraftNamesFileLineAndKey) {
  testing::TempDir dir("cli_check");
  const std::string bad = dir.write(
      "bad.toml", testing::replace_line(testing::read_text(testing::source_dir() + "/aircraft/aerosonde.toml"),
                                        "mass_kg", "mass_kg = -11.0"));
  const int line = testing::lines_starting_with(testing::read_text(bad), "mass_kg")[0];
  const Result r = run_cli("check '" + bad + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ":" + std::to_string(line) + ": key 'mass.mass_kg'"), std::string::npos) << r.err;
}

TEST(Cli, RunOfABadScenarioNamesFileLineAndKey) {
  testing::TempDir dir("cli_run");
  std::string text = testing::read_text(testing::source_dir() + "/scenarios/aerosonde_cruise.toml");
  text = testing::replace_line(text, "aircraft =", "aircraft = \"" + testing::source_dir() + "/aircraft/aerosonde.toml\"");
  text = testing::replace_line(text, "dt_s", "dt_s = -0.01");
  const std::string bad = dir.write("bad_scenario.toml", text);
  const int line = testing::lines_starting_with(text, "dt_s")[0];
  const Result r = run_cli("run '" + bad + "' --out '" + dir.file("out.csv") + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ":" + std::to_string(line) + ": key 'dt_s': expected a time step > 0"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.csv")));
}

TEST(Cli, RunJsonIsOneObject) {
  testing::TempDir dir("cli_run_json");
  const Result r = run_cli("run scenarios/nesc/atmos_01.toml --duration-s 1 --json --out '" + dir.file("o.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = one_object(r.out);
  EXPECT_EQ(j["steps"].get<long>(), 200);  // 1 s at the scenario's 5 ms
  EXPECT_NEAR(j["end_time_s"].get<double>(), 1.0, 1e-12);
}

// Nothing is written unasked (issue 16 item 18): a scenario without an [output] file, run with
// no --out and no --csv from an empty folder, leaves it empty; a folder made for --out is named.
TEST(Cli, NothingIsWrittenUnaskedAndEveryFolderMadeIsNamed) {
  testing::TempDir dir("unasked");
  const std::string src = testing::source_dir();
  std::string scenario = testing::read_text(src + "/scenarios/sphere_launch.toml");
  std::string kept;
  for (std::size_t i = 0, j; i < scenario.size(); i = j + 1) {  // drop the [output] file line
    j = scenario.find('\n', i);
    if (j == std::string::npos) j = scenario.size();
    const std::string line = scenario.substr(i, j - i);
    if (line.rfind("file =", 0) == 0 || line.rfind("file=", 0) == 0) continue;
    if (line.rfind("aircraft =", 0) == 0) {
      kept += "aircraft = \"" + src + "/aircraft/nesc_sphere.toml\"\n";
      continue;
    }
    kept += line + "\n";
  }
  const std::string path = dir.write("s.toml", kept);
  std::filesystem::create_directories(dir.file("cwd"));
  const Result r = testing::run_fdmkit("run '" + path + "' --duration-s 1", testing::Stderr::Separate, dir.file("cwd"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("no CSV written (ask for one with --out F.csv or [output] file in the scenario)"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::is_empty(dir.file("cwd")));
  const Result perf = testing::run_fdmkit("perf simulate '" + src + "/scenarios/perf/jet_climb.toml'", testing::Stderr::Separate,
                                          dir.file("cwd"));
  EXPECT_EQ(perf.status, 0) << perf.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir.file("cwd")));
  const Result out = testing::run_fdmkit("run '" + path + "' --duration-s 1 --out new/run.csv", testing::Stderr::Separate,
                                         dir.file("cwd"));
  EXPECT_EQ(out.status, 0) << out.err;
  EXPECT_NE(out.out.find("created the folder new\n"), std::string::npos) << out.out;
  EXPECT_NE(out.out.find("to new/run.csv (and new/run.json)"), std::string::npos) << out.out;
}

// The trim condition on the command line, in any unit the files take (issue 16 item 23): it
// replaces the scenario's [trim], its kind follows from its keys, and a bad value names the flag.
TEST(Cli, TrimTakesItsConditionOnTheCommandLineInAnyUnit) {
  const Result r = run_cli("trim scenarios/aerosonde_trim.toml --tas-kt 50 --bank-deg 30 --alt-msl-ft 1000 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = one_object(r.out);
  EXPECT_EQ(j["trim"]["request"]["kind"], "level_turn");
  EXPECT_NEAR(j["trim"]["request"]["tas_mps"].get<double>(), 50.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(j["trim"]["request"]["alt_msl_m"].get<double>(), 304.8, 1e-9);
  EXPECT_NEAR(j["trim"]["attitude"]["phi_deg"].get<double>(), 30.0, 1e-9);
  EXPECT_TRUE(j["trim"]["converged"].get<bool>());
  EXPECT_NE(j["source"].get<std::string>().find("command line"), std::string::npos);
  const Result climb = run_cli("modes scenarios/aerosonde_trim.toml --tas-mps 25 --flight-path-deg 3 --json");
  ASSERT_EQ(climb.status, 0) << climb.err;
  EXPECT_NEAR(one_object(climb.out)["trim"]["attitude"]["gamma_deg"].get<double>(), 3.0, 1e-9);
  const Result lin = run_cli("linearize scenarios/aerosonde_trim.toml --tas-kt 50 --json");
  ASSERT_EQ(lin.status, 0) << lin.err;
  EXPECT_NEAR(one_object(lin.out)["trim"]["request"]["tas_mps"].get<double>(), 50.0 * 1852.0 / 3600.0, 1e-12);
  const Result bad = run_cli("trim scenarios/aerosonde_trim.toml --tas-kt 50 --bank-deg abc");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "fdmkit: error: the command line: key '--bank-deg': expected a finite number, got 'abc'\n");
  const Result negative = run_cli("trim scenarios/aerosonde_trim.toml --tas-kt -50");
  EXPECT_EQ(negative.status, 2);
  EXPECT_EQ(negative.err, "fdmkit: error: the command line: key '--tas-kt': expected an airspeed > 0\n");
  const Result typo = run_cli("trim scenarios/aerosonde_trim.toml --tas-kts 50");
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.err.find("did you mean '--tas-kt'?"), std::string::npos) << typo.err;
}

}  // namespace
}  // namespace fdmkit

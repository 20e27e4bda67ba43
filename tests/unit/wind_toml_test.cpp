// The [wind] section of a scenario: every documented key, and errors naming file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "fdmkit/io/error.hpp"
#include "fdmkit/io/wind_toml.hpp"

namespace fdmkit {
namespace {

using Eigen::Vector3d;
using std::numbers::pi;
constexpr double kFt = 0.3048;

WindField parse(const std::string& text, const std::filesystem::path& dir = ".") {
  const toml::table root = toml::parse(std::string_view(text), std::string_view("scenario.toml"));
  return io::parse_wind(*root["wind"].as_table(), "scenario.toml", dir);
}

void expect_error(const std::string& text, int line, const std::string& key, const std::string& fragment) {
  try {
    parse(text);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), "scenario.toml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(WindToml, SteadyForms) {
  auto w = parse("[wind]\nsteady_ned_mps = [1, -2, 0.5]\n");
  EXPECT_TRUE(w.velocity_N(0, 0).isApprox(Vector3d(1, -2, 0.5)));
  w = parse("[wind]\nspeed_kt = 20\nfrom_deg = 270\n");  // NESC case 7 is 20 ft/s from the west
  EXPECT_NEAR(w.velocity_N(0, 0).y(), 20 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(w.velocity_N(0, 0).x(), 0.0, 1e-12);
  w = parse("[wind]\nspeed_ftps = 20\nfrom_deg = 270\n");
  EXPECT_NEAR(w.velocity_N(0, 0).y(), 20 * kFt, 1e-12);
}

TEST(WindToml, NescCase8AsLinearShear) {
  const auto w = parse(
      "[wind]\n"
      "shear = { profile = \"linear\", a_ned_ftps = [0, -20, 0], b_ned_per_s = [0, 0.003, 0] }\n");
  EXPECT_NEAR(w.velocity_N(0, 30000 * kFt).y(), 70 * kFt, 1e-12);
  EXPECT_NEAR(w.velocity_N(0, 0).y(), -20 * kFt, 1e-12);
}

TEST(WindToml, PowerAndLogShear) {
  auto w = parse(
      "[wind.shear]\nprofile = \"power\"\nspeed_ref_mps = 8\nheight_ref_m = 10\nexponent = 0.2\n"
      "from_deg = 180\nground_alt_msl_m = 50\n");
  EXPECT_NEAR(w.velocity_N(0, 90).x(), 8 * std::pow(4.0, 0.2), 1e-12);  // from the south: +north
  w = parse(
      "[wind.shear]\nprofile = \"log\"\nspeed_ref_mps = 8\nheight_ref_ft = 33\nroughness_m = 0.1\n"
      "from_deg = 90\n");
  EXPECT_NEAR(w.velocity_N(0, 50).y(), -8 * std::log(50 / 0.1) / std::log(33 * kFt / 0.1), 1e-12);
}

TEST(WindToml, GustsFileAndTurbulence) {
  const auto dir = std::filesystem::temp_directory_path() / "fdmkit_wind_toml_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "winds.csv") << "time_s,wind_north_mps,wind_east_mps\n0,0,0\n10,10,0\n";
  const auto w = parse(
      "[wind]\n"
      "file = \"winds.csv\"\n"
      "[[wind.gust]]\n"
      "start_s = 2\nlength_m = 60\namplitude_mps = 6\naxis = \"body_w\"\n"
      "[[wind.gust]]\n"
      "start_s = 0\nduration_s = 4\namplitude_kt = 10\naxis = \"east\"\nshape = \"pulse\"\n"
      "[wind.turbulence]\n"
      "model = \"vonkarman\"\nspec = \"1797\"\nseverity = \"severe\"\nseed = 42\nwingspan_m = 2.9\n",
      dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(w.spec().gusts.size(), 2u);
  EXPECT_EQ(w.spec().gusts[0].axis, GustAxis::BodyW);
  EXPECT_EQ(w.spec().gusts[1].shape, GustShape::Pulse);
  WindQuery q;
  q.time_s = 3;
  q.tas_mps = 30;  // 30 m into the 60 m gust: 3 m/s down; table at 3 s: 3 m/s north;
                   // pulse at 3 s of 4 s: 10 kt * (1 - cos(3 pi / 4)) / 2 east
  const Vector3d v = w.velocity_N(q);
  EXPECT_NEAR(v.x(), 3.0, 1e-12);
  EXPECT_NEAR(v.y(), 10 * 1852.0 / 3600.0 * 0.5 * (1 - std::cos(0.75 * pi)), 1e-12);
  EXPECT_NEAR(v.z(), 3.0, 1e-12);
  ASSERT_TRUE(w.turbulence());
  EXPECT_EQ(w.turbulence()->form, TurbulenceForm::VonKarman);
  EXPECT_EQ(w.turbulence()->standard, TurbulenceStandard::MilHdbk1797);
  EXPECT_EQ(w.turbulence()->severity, TurbulenceSeverity::Severe);
  EXPECT_EQ(w.turbulence()->seed, 42u);
  EXPECT_EQ(w.turbulence()->wingspan_m, 2.9);
  EXPECT_FALSE(w.turbulence()->sigma_uvw_mps);
}

TEST(WindToml, TurbulenceIntensityByValue) {
  auto w = parse("[wind.turbulence]\nmodel = \"dryden\"\nsigma_mps = 1.5\n");
  EXPECT_EQ(w.turbulence()->standard, TurbulenceStandard::MilF8785C);
  EXPECT_EQ((*w.turbulence()->sigma_uvw_mps)[1], 1.5);
  EXPECT_EQ(w.turbulence()->seed, 1u);
  w = parse("[wind.turbulence]\nmodel = \"dryden\"\nsigma_uvw_ftps = [1, 2, 3]\n");
  EXPECT_NEAR((*w.turbulence()->sigma_uvw_mps)[2], 3 * kFt, 1e-15);
}

TEST(WindToml, Errors) {
  expect_error("[wind]\nsteady_ned_mps = [0, 0, 0]\nbogus = 1\n", 3, "wind.bogus", "unknown key");
  expect_error("[wind]\nspeed_mps = 5\n", 2, "wind.from_deg", "together");
  expect_error("[wind]\nspeed_mps = 5\nspeed_kt = 5\nfrom_deg = 0\n", 3, "wind.speed_kt", "not both");
  expect_error("[wind]\nsteady_ned_mps = [0, 0]\n", 2, "wind.steady_ned_mps", "3 numbers");
  expect_error("[wind]\nsteady_ned_mps = [0, 0, 0]\nspeed_mps = 5\nfrom_deg = 0\n", 3, "wind.speed_mps",
               "not both");
  expect_error("[wind]\nshear = { profile = \"cubic\" }\n", 2, "wind.shear.profile", "\"linear\"");
  expect_error("[wind]\nshear = { profile = \"linear\", c_ned_mps = [0, 0, 0] }\n", 2, "wind.shear.c_ned_mps",
               "unknown key");
  expect_error("[wind.shear]\nprofile = \"log\"\nspeed_ref_mps = 5\nheight_ref_m = 10\nfrom_deg = 0\nroughness_m = 11\n",
               6, "wind.shear.roughness_m", "0 < z0");
  expect_error("[[wind.gust]]\nstart_s = 0\namplitude_mps = 1\naxis = \"body_w\"\n", 1, "wind.gust[0].length_m",
               "exactly one of length_m");
  expect_error("[[wind.gust]]\nstart_s = 0\namplitude_mps = 1\nlength_m = 5\naxis = \"up\"\n", 5,
               "wind.gust[0].axis", "got \"up\"");
  expect_error("[[wind.gust]]\nstart_s = 0\namplitude_mps = 1\nlength_m = 5\naxis = \"north\"\nwidth_m = 3\n", 6,
               "wind.gust[0].width_m", "unknown key");
  expect_error("[wind.turbulence]\nmodel = \"kaimal\"\nseverity = \"light\"\n", 2, "wind.turbulence.model",
               "\"dryden\" or \"vonkarman\"");
  expect_error("[wind.turbulence]\nmodel = \"dryden\"\nseverity = \"light\"\nsigma_mps = 1\n", 4,
               "wind.turbulence.sigma_mps", "exactly one of severity");
  expect_error("[wind.turbulence]\nmodel = \"dryden\"\n", 1, "wind.turbulence.severity", "exactly one of severity");
  expect_error("[wind.turbulence]\nmodel = \"dryden\"\nseverity = \"extreme\"\n", 3, "wind.turbulence.severity",
               "\"light\"");
  expect_error("[wind.turbulence]\nmodel = \"dryden\"\nseverity = \"light\"\nseed = -1\n", 4,
               "wind.turbulence.seed", "an integer >= 0");
  expect_error("[wind.turbulence]\nmodel = \"dryden\"\nseverity = \"light\"\nscale_m = 3\n", 4,
               "wind.turbulence.scale_m", "unknown key");
  expect_error("[wind]\nfile = \"no_such_winds.csv\"\n", 2, "wind.file", "no file at");
}

// Before: "missing: from_deg" for the first (blaming the key that is there under another
// spelling), "unknown key" with no name for the second.
TEST(WindToml, AMisspeltKeyIsNamedWithTheKeyMeant) {
  expect_error("[wind]\nspeed_kt = 20\nform_deg = 270\n", 3, "wind.form_deg",
               "a known key (unknown key; did you mean 'from_deg'? See docs/wind-and-turbulence.md)");
  expect_error("[wind]\nsteady_ned_mps = [1, 0, 0]\n[wind.turbulence]\nmodel = \"dryden\"\nseverity = \"light\"\n"
               "sede = 3\n",
               6, "wind.turbulence.sede", "did you mean 'seed'?");
}

}  // namespace
}  // namespace fdmkit

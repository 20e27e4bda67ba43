// The [trim] section of a scenario: keys with units, one airspeed, kind-specific keys, errors
// that name file, line and key; apply_trim sets the initial condition and controls.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "fdmkit/io/trim_toml.hpp"
#include "fdmkit/math/units.hpp"

namespace fdmkit {
namespace {

std::optional<TrimRequest> parse(const std::string& text) {
  const toml::table t = toml::parse(std::string_view(text), std::string_view("test.toml"));
  TomlSection root(t, "test.toml", "");
  return parse_trim_section(root);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(TrimToml, NoSectionNoRequest) { EXPECT_FALSE(parse("name = 'x'\n").has_value()); }

TEST(TrimToml, ReadsEveryKindWithUnits) {
  auto r = parse("[trim]\nkind = 'climb'\ncas_kt = 100.0\nalt_msl_ft = 5000.0\nheading_deg = 90.0\nflight_path_deg = 3.0\n");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, TrimKind::Climb);
  EXPECT_EQ(r->airspeed_kind, AirspeedKind::Cas);
  EXPECT_DOUBLE_EQ(r->airspeed, 100.0 * units::kKtToMps);
  EXPECT_DOUBLE_EQ(*r->alt_msl_m, 5000.0 * units::kFtToM);
  EXPECT_DOUBLE_EQ(*r->heading_rad, units::deg(90.0));
  EXPECT_DOUBLE_EQ(*r->flight_path_rad, units::deg(3.0));
  r = parse("[trim]\nkind = 'level_turn'\nmach = 0.3\nturn_rate_degps = 3.0\nfixed = ['throttle_frac']\n");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->airspeed_kind, AirspeedKind::Mach);
  EXPECT_DOUBLE_EQ(*r->turn_rate_radps, units::deg(3.0));
  EXPECT_FALSE(r->alt_msl_m.has_value());  // from [initial]
  ASSERT_EQ(r->fixed.size(), 1u);
  EXPECT_EQ(r->fixed[0], Control::Throttle);
  r = parse("[trim]\nkind = 'pullup'\neas_mps = 50.0\nload_factor = 3.0\n");
  EXPECT_DOUBLE_EQ(r->load_factor, 3.0);
  r = parse("[trim]\nkind = 'steady_sideslip'\ntas_mps = 30.0\nbeta_deg = 4.0\n");
  EXPECT_DOUBLE_EQ(r->beta_rad, units::deg(4.0));
  r = parse("[trim]\nkind = 'on_ground'\n");
  EXPECT_EQ(r->kind, TrimKind::OnGround);
  EXPECT_FALSE(r->longitudinal_only);
  r = parse("[trim]\ntas_mps = 20.0\naxes = 'longitudinal'\n");
  EXPECT_TRUE(r->longitudinal_only);
}

TEST(TrimToml, ErrorsNameTheKey) {
  EXPECT_NE(error_of("[trim]\nkind = 'loop'\ntas_mps = 20.0\n").find("test.toml:2: key 'trim.kind': unknown trim kind 'loop'"),
            std::string::npos) << error_of("[trim]\nkind = 'loop'\ntas_mps = 20.0\n");
  EXPECT_NE(error_of("[trim]\ntas_mps = 20.0\neas_mps = 20.0\n").find("give the airspeed once"), std::string::npos);
  EXPECT_NE(error_of("[trim]\nalt_msl_m = 0.0\n").find("give the airspeed once"), std::string::npos);
  EXPECT_NE(error_of("[trim]\ntas_mps = 20.0\nflight_path_deg = 2.0\n").find("'trim.flight_path_deg': only for kind = \"climb\""),
            std::string::npos);
  EXPECT_NE(error_of("[trim]\nkind = 'climb'\ntas_mps = 20.0\n").find("exactly one of flight_path_deg or climb_rate_mps"),
            std::string::npos);
  EXPECT_NE(error_of("[trim]\nkind = 'level_turn'\ntas_mps = 20.0\nbank_deg = 20.0\nturn_rate_degps = 3.0\n")
                .find("exactly one of bank_deg or turn_rate_degps"),
            std::string::npos);
  EXPECT_NE(error_of("[trim]\nkind = 'pullup'\ntas_mps = 20.0\n").find("needs its load factor"), std::string::npos);
  EXPECT_NE(error_of("[trim]\ntas_mps = 20.0\nfixed = ['flap_rad']\n").find("unknown trim control 'flap_rad'"),
            std::string::npos);
  EXPECT_NE(error_of("[trim]\ntas_mps = 20.0\nspeed_mps = 3.0\n").find("speed_mps"), std::string::npos);
  EXPECT_NE(error_of("[trim]\ntas_furlong = 20.0\n").find("unknown unit 'furlong'"), std::string::npos);
  EXPECT_NE(error_of("[trim]\ntas_mps = 20.0\naxes = 'lateral'\n").find("'trim.axes': expected \"all\""), std::string::npos);
  EXPECT_NE(error_of("[trim]\nkind = 'level_turn'\ntas_mps = 20.0\nbank_deg = 20.0\naxes = 'longitudinal'\n")
                .find("a longitudinal-only trim is for straight_level, climb or pullup"),
            std::string::npos);
}

// Before: "key 'trim.tas_mps': give the airspeed once ..." and "key 'trim.headnig_deg': unknown key".
TEST(TrimToml, AMisspeltKeyIsNamedWithTheKeyMeant) {
  EXPECT_EQ(error_of("[trim]\ntsa_mps = 20.0\n"), "test.toml:2: key 'trim.tsa_mps': unknown key; did you mean 'tas_mps'?");
  EXPECT_EQ(error_of("[trim]\ntas_mps = 20.0\nheadnig_deg = 90.0\n"),
            "test.toml:3: key 'trim.headnig_deg': unknown key; did you mean 'heading_deg'?");
  EXPECT_EQ(error_of("[trim]\nTAS_mps = 20.0\n"),
            "test.toml:2: key 'trim.TAS_mps': unknown key; did you mean 'tas_mps'? (names are case-sensitive)");
}

TEST(TrimToml, ApplyTrimSetsTheInitialConditionAndControls) {
  Scenario s;
  s.initial.position = Geodetic{0.1, 0.2, 100.0};
  TrimResult t;
  t.initial.position = Geodetic{0.0, 0.0, 500.0};
  t.initial.attitude_N = {0.01, 0.05, 1.0};
  t.initial.v_EB_N = Vec3(20.0, 1.0, -0.5);
  t.initial.w_B = Vec3(0.0, 0.01, 0.02);
  t.controls[Control::Elevator] = -0.1;
  t.controls[Control::Throttle] = 0.6;
  apply_trim(s, t);
  EXPECT_DOUBLE_EQ(s.initial.position.lat, 0.1);  // the scenario's position stays
  EXPECT_DOUBLE_EQ(s.initial.position.alt, 500.0);
  EXPECT_DOUBLE_EQ(s.initial.attitude_N.theta, 0.05);
  EXPECT_EQ(s.initial.v_EB_N, Vec3(20.0, 1.0, -0.5));
  EXPECT_EQ(s.initial.w_B, Vec3(0.0, 0.01, 0.02));
  EXPECT_EQ(s.initial.rates_frame, RatesFrame::Ned);
  EXPECT_DOUBLE_EQ(s.base_controls[Control::Throttle], 0.6);
}

}  // namespace
}  // namespace fdmkit

// Unknown and misspelt keys and sections in the shared TOML reader: each is named with its file
// and line, with the known name it most likely meant.
#include <gtest/gtest.h>

#include <string>

#include "fdmkit/io/error.hpp"
#include "fdmkit/io/toml_reader.hpp"

namespace fdmkit {
namespace {

// The message a reader's step throws on `text` ("" when it throws nothing).
template <class Read>
std::string message_of(const std::string& text, Read read) {
  const toml::table t = parse_toml_string(text, "f.toml");
  TomlSection root(t, "f.toml", "");
  try {
    read(root);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(TomlReader, AnUnknownKeySuggestsTheNearestKeyTheReaderAskedFor) {
  const std::string text = "duration_s = 1.0\ndt_s = 0.1\nintegrater = \"rk4\"\n";
  EXPECT_EQ(message_of(text, [](TomlSection& r) {
              r.require_quantity("duration", Dim::Time);
              r.require_quantity("dt", Dim::Time);
              r.string("integrator");
              r.reject_unknown();
            }),
            "f.toml:3: key 'integrater': unknown key; did you mean 'integrator'?");
}

TEST(TomlReader, AnUnknownKeyFarFromEveryKnownOneHasNoSuggestion) {
  EXPECT_EQ(message_of("mass_kg = 1.0\ncolour = \"red\"\n", [](TomlSection& r) {
              r.require_quantity("mass", Dim::Mass);
              r.reject_unknown();
            }),
            "f.toml:2: key 'colour': unknown key");
}

TEST(TomlReader, AMisCasedRequiredKeyIsNamedNotReportedMissing) {
  // Before: "f.toml:1: key 'mass.ixx_kgm2': missing required key (units: kgm2, slugft2)".
  EXPECT_EQ(message_of("[mass]\nIxx_kgm2 = 0.8\n", [](TomlSection& r) {
              r.section("mass")->require_quantity("ixx", Dim::Inertia);
            }),
            "f.toml:2: key 'mass.Ixx_kgm2': unknown key; did you mean 'ixx_kgm2'? (names are case-sensitive)");
}

TEST(TomlReader, AMisspeltRequiredSectionIsNamedNotReportedMissing) {
  const std::string text = "name = \"x\"\n\n[initail]\nalt_msl_m = 100.0\n";
  EXPECT_EQ(message_of(text, [](TomlSection& r) {
              if (!r.section("initial")) r.fail_missing("initial", "missing section [initial]");
            }),
            "f.toml:3: key 'initail': unknown section [initail]; did you mean [initial]?");
}

TEST(TomlReader, AMisspeltOptionalSectionIsNamedWithItsSuggestion) {
  EXPECT_EQ(message_of("[ouptut]\nfile = \"a.csv\"\n", [](TomlSection& r) {
              r.section("output");
              r.reject_unknown();
            }),
            "f.toml:1: key 'ouptut': unknown section [ouptut]; did you mean [output]?");
  EXPECT_EQ(message_of("[[inputs]]\nchannel = \"x\"\n", [](TomlSection& r) {
              r.sections("input");
              r.reject_unknown();
            }),
            "f.toml:1: key 'inputs': unknown section [[inputs]]; did you mean [[input]]?");
}

TEST(TomlReader, AMissingKeyIsNotBlamedOnAnotherKnownKeyTwoEditsAway) {
  // lon_deg is read after lat: its being unread yet must not make it the culprit for lat.
  EXPECT_EQ(message_of("lon_deg = 1.0\n", [](TomlSection& r) {
              r.require_quantity("lat", Dim::Angle);
              r.require_quantity("lon", Dim::Angle);
            }),
            "f.toml:1: key 'lat_rad': missing required key (units: rad, deg)");
}

TEST(TomlReader, ANonFiniteArrayElementIsReportedAtItsOwnLine) {
  EXPECT_EQ(message_of("alpha_deg = [\n  0.0,\n  nan,\n]\n", [](TomlSection& r) { r.numbers("alpha_deg"); }),
            "f.toml:3: key 'alpha_deg': expected finite numbers (element 1 is nan)");
}

}  // namespace
}  // namespace fdmkit

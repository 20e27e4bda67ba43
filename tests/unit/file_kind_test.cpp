// Every bundled TOML file is told for what it is (so that no command refuses a file it takes),
// and the markers of each kind are the ones the formats define.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fdmkit/io/file_kind.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

namespace fs = std::filesystem;

FileKind kind_of(const fs::path& p) { return guess_file_kind(parse_toml_file(p.string())).kind; }

// The kind every file of a folder (and its subfolders) must have.
void expect_all(const std::string& folder, FileKind want, bool recurse, int& seen) {
  const fs::path dir = fs::path(testing::source_dir()) / folder;
  auto check = [&](const fs::directory_entry& e) {
    if (!e.is_regular_file() || e.path().extension() != ".toml") return;
    if (recurse && e.path().parent_path().filename() == "perf") return;  // point-mass scenarios
    EXPECT_EQ(static_cast<int>(kind_of(e.path())), static_cast<int>(want)) << e.path() << " is not " << file_kind_name(want);
    ++seen;
  };
  if (recurse)
    for (const auto& e : fs::recursive_directory_iterator(dir)) check(e);
  else
    for (const auto& e : fs::directory_iterator(dir)) check(e);
}

TEST(FileKind, EveryBundledFileIsToldForWhatItIs) {
  int seen = 0;
  expect_all("aircraft", FileKind::Aircraft, false, seen);
  expect_all("aircraft/perf", FileKind::PerformanceParameters, false, seen);
  expect_all("scenarios", FileKind::Scenario, true, seen);
  expect_all("scenarios/perf", FileKind::PointMassScenario, false, seen);
  expect_all("campaigns", FileKind::Campaign, false, seen);
  EXPECT_GT(seen, 40);
}

TEST(FileKind, TheEvidenceNamesTheSections) {
  const auto a = guess_file_kind(parse_toml_string("name = 'x'\n[mass]\n[reference]\n", "a.toml"));
  EXPECT_EQ(a.kind, FileKind::Aircraft);
  EXPECT_EQ(a.evidence, "it has [mass] and [reference]");
  const auto s = guess_file_kind(parse_toml_string("aircraft = 'a.toml'\n[initial]\n", "s.toml"));
  EXPECT_EQ(s.kind, FileKind::Scenario);
  EXPECT_EQ(s.evidence, "it has aircraft = and [initial]");
  EXPECT_EQ(guess_file_kind(parse_toml_string("name = 'x'\n", "u.toml")).kind, FileKind::Unknown);
}

}  // namespace
}  // namespace fdmkit

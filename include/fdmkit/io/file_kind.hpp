#pragma once
// Which kind of fdmkit TOML file a table is, told by its sections, so that a file given to the
// wrong command (an aircraft to `run`, a scenario to `check`) is named for what it is.
#include <string>

#include <toml++/toml.h>

namespace fdmkit {

enum class FileKind { Aircraft, PerformanceParameters, Scenario, PointMassScenario, Campaign, Unknown };

struct FileKindGuess {
  FileKind kind = FileKind::Unknown;
  std::string evidence;  // what gave it away: "it has [mass] and [reference]"
};

FileKindGuess guess_file_kind(const toml::table& root);

// "an aircraft file", "a scenario file" ...
std::string file_kind_name(FileKind kind);

}  // namespace fdmkit

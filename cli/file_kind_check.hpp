#pragma once
// A check for a command's file argument: a file of another kind (an aircraft given to `run`, a
// scenario to `check`) is refused by what it is and which command takes it, instead of with the
// first key the wrong loader misses.
#include <algorithm>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "fdmkit/io/error.hpp"
#include "fdmkit/io/file_kind.hpp"
#include "fdmkit/io/toml_reader.hpp"

namespace fdmkit::cli {

inline std::string commands_taking(FileKind kind) {
  switch (kind) {
    case FileKind::Aircraft: return "fdmkit check, stability or perf";
    case FileKind::PerformanceParameters: return "fdmkit perf";
    case FileKind::Scenario: return "fdmkit run, trim, linearize or modes";
    case FileKind::PointMassScenario: return "fdmkit perf simulate";
    case FileKind::Campaign: return "fdmkit montecarlo";
    case FileKind::Unknown: break;
  }
  return "another command";
}

// `command` takes files of the kinds `accepted`. A file of
// an unknown kind or with a syntax error passes: its loader says what is wrong with it.
inline CLI::Validator file_of_kind(std::vector<FileKind> accepted, std::string command) {
  return CLI::Validator(
      [accepted, command](std::string& path) -> std::string {
        FileKindGuess g;
        try {
          g = guess_file_kind(parse_toml_file(path));
        } catch (const ModelError&) {
          return "";
        }
        if (g.kind == FileKind::Unknown || std::find(accepted.begin(), accepted.end(), g.kind) != accepted.end())
          return "";
        // A ModelError (not CLI11's ValidationError) so that it reads like every other file error.
        std::string takes;
        for (FileKind k : accepted) takes += (takes.empty() ? "" : " or ") + file_kind_name(k);
        throw ModelError(path, 0, "",
                         "this is " + file_kind_name(g.kind) + " (" + g.evidence + "), but fdmkit " + command +
                             " takes " + takes + "; give it to " + commands_taking(g.kind));
      },
      "");
}

}  // namespace fdmkit::cli

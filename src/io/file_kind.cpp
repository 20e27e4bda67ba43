#include "fdmkit/io/file_kind.hpp"

namespace fdmkit {

FileKindGuess guess_file_kind(const toml::table& t) {
  const auto has = [&](const char* key) { return t.contains(key); };
  // From the most specific marker to the least: a scenario names its aircraft, a point-mass
  // scenario its parameters, a campaign its scenario; an aircraft file names none of them.
  if (has("scenario") && (has("dispersion") || has("runs")))
    return {FileKind::Campaign, "it has scenario = and [[dispersion]]"};
  if (has("parameters") && has("simulation"))
    return {FileKind::PointMassScenario, "it has parameters = and [simulation]"};
  if (has("aircraft") && (has("initial") || has("environment")))
    return {FileKind::Scenario, std::string("it has aircraft = and ") + (has("initial") ? "[initial]" : "[environment]")};
  if (has("mass") && has("reference")) return {FileKind::Aircraft, "it has [mass] and [reference]"};
  if (has("daveml") && !has("aircraft")) return {FileKind::Aircraft, "it has [daveml] blocks"};
  if (has("weight_n") || has("cd0")) return {FileKind::PerformanceParameters, "it has weight and cd0 at the top"};
  return {};
}

std::string file_kind_name(FileKind kind) {
  switch (kind) {
    case FileKind::Aircraft: return "an aircraft file";
    case FileKind::PerformanceParameters: return "a performance parameter file";
    case FileKind::Scenario: return "a scenario file";
    case FileKind::PointMassScenario: return "a point-mass scenario file";
    case FileKind::Campaign: return "a Monte Carlo campaign file";
    case FileKind::Unknown: break;
  }
  return "an fdmkit file";
}

}  // namespace fdmkit

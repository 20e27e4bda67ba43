#pragma once
// Reading TOML sections with the house rules: every key carries its unit, every value is checked
// (type, finiteness), unknown keys are errors, and every error names file, line, key and what was
// expected. Used by the aircraft and scenario loaders.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "fdmkit/math/rotation.hpp"

namespace fdmkit {

enum class Dim { None, Length, Area, Mass, Inertia, Speed, Angle, AngularRate, Force, Time,
                 Pressure, TemperatureDelta, Frequency, Power, Stiffness, Damping, Acceleration,
                 Volume, Density };

class TomlSection {
 public:
  TomlSection(const toml::table& table, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;                         // line of the section itself
  int line_of(std::string_view key) const;  // line of a key (or of the section)
  bool has(std::string_view key) const;
  std::vector<std::string> keys() const;
  // Is any key of the form <base>_<unit> present?
  bool has_quantity(std::string_view base) const;
  // The key a quantity was given as (alt_msl_ft ...), so that a message about its value names
  // the key the user wrote; <base>_<SI unit> when it is absent.
  std::string quantity_key(std::string_view base, Dim dim) const;

  std::optional<double> number(std::string_view key);
  double require_number(std::string_view key);
  std::optional<bool> boolean(std::string_view key);
  std::optional<std::string> string(std::string_view key);
  std::string require_string(std::string_view key);
  std::optional<std::vector<double>> numbers(std::string_view key);
  std::optional<std::vector<std::string>> strings(std::string_view key);

  // A physical quantity given as <base>_<unit> (alt_msl_m or alt_msl_ft ...), returned in SI.
  std::optional<double> quantity(std::string_view base, Dim dim);
  double require_quantity(std::string_view base, Dim dim);
  std::optional<Vec3> vec3_quantity(std::string_view base, Dim dim);
  Vec3 require_vec3_quantity(std::string_view base, Dim dim);
  std::optional<Vec3> vec3(std::string_view key);

  std::optional<TomlSection> section(std::string_view key);
  std::vector<TomlSection> sections(std::string_view key);  // array of tables
  const toml::node* raw(std::string_view key);              // marks the key used

  // Throws for the first key that no reader asked for, naming the nearest name it asked for
  // (the same ignoring case first, then by edit distance) as the likely intended one.
  void reject_unknown() const;

  [[noreturn]] void fail(std::string_view key, const std::string& expected) const;
  // The same at a given line: an element of a multi-line array.
  [[noreturn]] void fail_at(int line, std::string_view key, const std::string& expected) const;
  // For a required key or section that is absent. When a key of this table that no reader read
  // is one slip away from it (another case, one typo: [initail], Ixx_kgm2), that key is the
  // fault: it is named as unknown, with the missing name as the suggestion.
  [[noreturn]] void fail_missing(std::string_view key, const std::string& expected) const;

 private:
  std::string qualified(std::string_view key) const;
  const toml::node* get(std::string_view key);
  void ask_quantity(std::string_view base, Dim dim) const;
  bool used(std::string_view key) const;
  // The unknown-key error for `key`, suggesting `suggestion` when there is one.
  [[noreturn]] void fail_unknown(const std::string& key, const std::optional<std::string>& suggestion) const;
  [[noreturn]] void fail_missing_any(const std::vector<std::string>& names, std::string_view key,
                                     const std::string& expected) const;
  const toml::table& table_;
  std::string file_;
  std::string path_;
  std::vector<std::string> used_;
  // Every name a reader asked for, given or not (has() too): the names a typo is matched against.
  mutable std::vector<std::string> asked_;
};

// Parses a TOML file; a syntax error becomes a ModelError with file and line.
toml::table parse_toml_file(const std::string& path);
// The same for TOML text in memory (fuzzers, Python strings, tests); `file` names it in errors.
toml::table parse_toml_string(std::string_view text, const std::string& file);

// Unit suffixes known for a dimension and their factors to SI.
struct UnitFactor {
  std::string_view suffix;
  double to_si;
};
const std::vector<UnitFactor>& units_for(Dim dim);

}  // namespace fdmkit

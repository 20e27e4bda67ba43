#pragma once
// Builds the one DaveProgram tape of a JSBSim aircraft: a slot per property (names normalised, so
// `a/b[0]/c` and `a/b/c` are one property, as in JSBSim's property tree), constants, and the
// instructions of every <function> and <table>. Reads are recorded with their line so that a
// property read but never written, computed or declared is an error naming where it is read.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <pugixml.hpp>

#include "fdmkit/model/dave_program.hpp"
#include "fdmkit/model/jsbsim_model.hpp"

namespace fdmkit {

// Where a node of a JSBSim file came from: the file and the line.
struct JsbFile {
  std::string path;
  std::string text;  // the whole file, for line numbers
  std::vector<std::ptrdiff_t> line_starts;
  int line_of(const pugi::xml_node& n) const;
};

class JsbsimTape {
 public:
  using Op = DaveProgram::Op;

  JsbsimTape();

  // --- properties ---
  static std::string normalise(std::string name);  // trims, drops "[0]" and a leading '/'
  // The slot of a property read by `n` (created on first use; a built-in source is bound).
  int read(const std::string& name, const JsbFile& f, const pugi::xml_node& n);
  // The same for a read made elsewhere (a script), located by file and line.
  int read_at(const std::string& name, const std::string& file, int line);
  // The slot of a property this file writes or declares (a function's name, a component's output).
  int write(const std::string& name);
  // A property declared with a value (<property value=...>, metrics constants, script values).
  int declare(const std::string& name, double value);
  int find(const std::string& name) const;  // -1 if unknown
  bool is_written(int slot) const { return written_.count(slot) != 0; }
  bool is_constant(int slot) const { return is_constant_[static_cast<std::size_t>(slot)] != 0; }
  void set_default(int slot, double v) { prog_.defaults_[static_cast<std::size_t>(slot)] = v; }
  double default_of(int slot) const { return prog_.defaults_[static_cast<std::size_t>(slot)]; }
  // Every property read but neither written, declared nor a source: file:line of its first read.
  void check_reads() const;

  // --- code ---
  int constant(double v);
  int temp();
  int emit(Op op, int dst, int a, int b = -1);  // folds constants; returns the result slot
  int here() const { return static_cast<int>(prog_.tape_.size()); }
  // A forward jump taken when v[cond] is 0; patch_jump(at) points it at the next instruction.
  int emit_jump_if_false(int cond) {
    prog_.tape_.push_back({Op::JumpIfFalse, -1, cond, -1});
    return here() - 1;
  }
  void patch_jump(int at) { prog_.tape_[static_cast<std::size_t>(at)].dst = here(); }
  // A <function> element (its one operation child) into slot dst.
  void function(const JsbFile& f, const pugi::xml_node& fn, int dst);
  // Any operation, value, property or table element; result slot.
  int expr(const JsbFile& f, const pugi::xml_node& n);
  int table(const JsbFile& f, const pugi::xml_node& t);

  const std::vector<JsbSourceBinding>& sources() const { return sources_; }
  bool reads(JsbSource s) const;
  // Hands over the finished program and the slot names.
  DaveProgramPtr finish(std::vector<std::string>& names, std::vector<double>& defaults);

 private:
  [[noreturn]] void fail(const JsbFile& f, const pugi::xml_node& n, const std::string& what) const;
  int slot_for(const std::string& normalised);
  int nary(const JsbFile& f, const pugi::xml_node& n, Op op);
  int relation(const JsbFile& f, const pugi::xml_node& n, Op op);
  std::vector<int> operands(const JsbFile& f, const pugi::xml_node& n, std::size_t min, std::size_t max);

  DaveProgram prog_;
  std::vector<std::string> names_;          // per slot, "" for constants and temporaries
  std::vector<char> is_constant_;
  std::unordered_map<std::string, int> by_name_;
  std::map<std::uint64_t, int> constants_;
  std::set<int> written_;
  std::map<int, std::pair<std::string, int>> first_read_;  // slot -> file, line
  std::vector<JsbSourceBinding> sources_;
};


}  // namespace fdmkit

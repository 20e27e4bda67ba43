// The fdmkit command: every subcommand registers itself (cli/command_registry.hpp).
//
// Exit status, the same for every command (docs/errors.md, "Exit status"):
//   0 success (also --help and --version)
//   1 the analysis or run failed on valid input: a trim that does not converge, a run that went
//     non-finite, an output that cannot be written
//   2 bad input: a file (fdmkit::ModelError) or the command line (unknown command or option, a
//     value out of range, a missing argument: every CLI11 parse error)
//   3 internal error: any other exception, a bug to report
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/math/nearest_name.hpp"

namespace {

constexpr int kRunFailed = 1;
constexpr int kBadInput = 2;
constexpr int kInternalError = 3;

// The subcommands the parse went into, outermost first (run; perf, stall).
std::vector<const CLI::App*> parsed_chain(const CLI::App& app) {
  std::vector<const CLI::App*> chain{&app};
  while (!chain.back()->get_subcommands().empty()) chain.push_back(chain.back()->get_subcommands().front());
  return chain;
}

// Every flag spelling of a command: --duration-s, -h ...
std::vector<std::string> flags_of(const CLI::App& app) {
  std::vector<std::string> out;
  for (const CLI::Option* o : app.get_options()) {
    for (const auto& l : o->get_lnames()) out.push_back("--" + l);
    for (const auto& s : o->get_snames()) out.push_back("-" + s);
  }
  return out;
}

std::string command_path(const std::vector<const CLI::App*>& chain) {
  std::string s = "fdmkit";
  for (std::size_t i = 1; i < chain.size(); ++i) s += " " + chain[i]->get_name();
  return s;
}

// CLI11's "The following arguments were not expected: --durration-s 5" names the flag among
// its values; say which one is unknown and which flag of the command was meant.
bool explain_extras(const CLI::App& app) {
  for (const std::string& arg : app.remaining(true)) {
    if (arg.size() < 2 || arg[0] != '-') continue;
    const std::string flag = arg.substr(0, arg.find('='));
    const auto chain = parsed_chain(app);
    std::cerr << "fdmkit: error: unknown option '" << flag << "' for " << command_path(chain)
              << fdmkit::did_you_mean(flag, flags_of(*chain.back())) << " (see " << command_path(chain)
              << " --help)\n";
    return true;
  }
  return false;
}

// A CLI11 parse error as a message; a range check of cli_util.hpp reads "--duration-s must be
// > 0 (got -5)", not CLI11's "--duration-s: must be ...".
void print_parse_error(const CLI::ParseError& e) {
  std::string m = e.what();
  const auto at = m.find(": must be ");
  if (at != std::string::npos) m.erase(at, 1);
  std::cerr << "fdmkit: error: " << m << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fdmkit: a flight dynamics engine and toolkit"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(FDMKIT_VERSION) + " (" FDMKIT_GIT_REV ")");
  auto& registry = fdmkit::cli::command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (auto& entry : registry) entry.factory(app);
  std::vector<std::string> commands;
  for (const auto& e : registry) commands.push_back(e.name);
  // Name an unknown option or command instead of CLI11's generic "a subcommand is required".
  if (argc > 1 && argv[1][0] == '-') {
    const std::string first = argv[1];
    if (first != "-h" && first != "--help" && first != "--version") {
      std::cerr << "fdmkit: error: unknown option '" << first << "'"
                << fdmkit::did_you_mean(first, {"--help", "--version"}) << " (see fdmkit --help)\n";
      return kBadInput;
    }
  }
  if (argc > 1 && argv[1][0] != '-') {
    const std::string first = argv[1];
    if (std::find(commands.begin(), commands.end(), first) == commands.end()) {
      std::string known;
      for (const auto& c : commands) known += (known.empty() ? "" : ", ") + c;
      const std::string meant = fdmkit::did_you_mean(first, commands);
      std::cerr << "fdmkit: error: unknown command '" << first << "'" << meant
                << (meant.empty() ? "; the commands are: " : " The commands are: ") << known << "\n";
      return kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a Python module's own status; it has printed its message
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // An unknown flag is the cause of the error even when CLI11 first finds a required one
    // missing (`--otu x` for `--out x`): name it rather than the flag it stood for.
    const bool extras_first = dynamic_cast<const CLI::ExtrasError*>(&e) || dynamic_cast<const CLI::RequiredError*>(&e);
    if (!(extras_first && explain_extras(app))) print_parse_error(e);
    return kBadInput;
  } catch (const fdmkit::ModelError& e) {
    std::cerr << "fdmkit: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const fdmkit::RunError& e) {
    std::cerr << "fdmkit: error: " << e.what() << "\n";
    return kRunFailed;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "fdmkit: error: " << e.what() << "\n";  // an output folder that cannot be made
    return kRunFailed;
  } catch (const std::exception& e) {
    std::cerr << "fdmkit: internal error: " << e.what() << " (please report it)\n";
    return kInternalError;
  }
  return 0;
}

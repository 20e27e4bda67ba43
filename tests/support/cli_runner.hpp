#pragma once
// Runs the fdmkit command as a user meets it (through popen), for the command-line tests.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "support/bundled_files.hpp"

namespace fdmkit::testing {

struct CliResult {
  int status = -1;   // exit code (-1: it did not run or did not exit)
  std::string out;   // stdout, with stderr when merged
  std::string err;   // stderr, when kept apart
};

enum class Stderr { Merged, Separate };

// Runs a shell command line and captures its stdout.
inline CliResult run_command_line(const std::string& cmd) {
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// `fdmkit ARGS`, from `cwd` when given (else the test's working directory).
inline CliResult run_fdmkit(const std::string& args, Stderr mode = Stderr::Merged, const std::string& cwd = "") {
  const std::string cd = cwd.empty() ? "" : "cd '" + cwd + "' && ";
  const std::string cmd = cd + "'" + std::string(FDMKIT_CLI_PATH) + "' " + args;
  if (mode == Stderr::Merged) return run_command_line(cmd + " 2>&1");
  TempDir dir("cli_stderr");
  const std::string err_file = dir.file("stderr.txt");
  CliResult r = run_command_line(cmd + " 2>'" + err_file + "'");
  r.err = read_text(err_file);
  return r;
}

// `fdmkit ARGS --json`: exits 0 and prints exactly one JSON object.
inline nlohmann::json run_fdmkit_json(const std::string& args) {
  const CliResult r = run_fdmkit(args + " --json", Stderr::Separate);
  EXPECT_EQ(r.status, 0) << args << "\n" << r.out << r.err;
  return nlohmann::json::parse(r.out);
}

}  // namespace fdmkit::testing

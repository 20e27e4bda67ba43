#pragma once
// The error types every layer throws (the lowest layer, so none depends upward to throw). The one
// error type for bad user input: it names the file, the line, the key and what was expected.
#include <stdexcept>
#include <string>

namespace fdmkit {

class ModelError : public std::runtime_error {
 public:
  ModelError(std::string file, int line, std::string key, const std::string& expected)
      : std::runtime_error(format(file, line, key, expected)),
        file_(std::move(file)), line_(line), key_(std::move(key)), expected_(expected) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }  // the text after "key '...': "

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& expected) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) s += ":" + std::to_string(line);
    if (!key.empty()) s += ": key '" + key + "'";
    return s + ": " + expected;
  }
  std::string file_;
  int line_;
  std::string key_;
  std::string expected_;
};

// A run-time failure that is not the user's input (a solver that did not converge, an I/O failure).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fdmkit

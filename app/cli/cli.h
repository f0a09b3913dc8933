#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.h"

/// @file
/// The `asl` command line: a registry of commands, a flag reader that rejects unknown flags,
/// JSON output and a terminal progress bar. Each command lives in one `cmd_*.cpp` that calls
/// `RegisterCommand` from a static initialiser.

namespace asl::cli {

/// The flags of one command invocation: `--name value` or `--name=value`, and bare `--switch`.
/// Accessors consume flags; `Finish()` rejects what no accessor consumed.
class Arguments {
 public:
  Arguments(std::string command, std::vector<std::string> args);

  /// A required flag's value. @throws InputError "asl <command>: --flag is required (...)".
  std::string String(const std::string& flag, const std::string& what_it_is);
  std::string String(const std::string& flag, const std::string& default_value,
                     const std::string& what_it_is);
  std::optional<std::string> Optional(const std::string& flag);
  double Number(const std::string& flag, double default_value);
  long long Integer(const std::string& flag, long long default_value);
  /// A value from a fixed set, e.g. --noise default|none|strong.
  std::string Choice(const std::string& flag, const std::vector<std::string>& choices,
                     const std::string& default_value);
  /// A bare switch such as --json.
  bool Switch(const std::string& flag);
  /// Comma-separated numbers, e.g. --pose 1,2,0.5. @throws unless exactly `count` numbers.
  std::vector<double> Numbers(const std::string& flag, int count);

  /// @throws InputError naming the first flag no accessor consumed.
  void Finish() const;

  const std::string& command() const { return command_; }
  /// The flags exactly as given (to hand the invocation on to another process).
  const std::vector<std::string>& given() const { return given_; }

 private:
  struct Flag {
    std::string name;
    std::optional<std::string> value;
    bool used = false;
  };
  Flag* Find(const std::string& flag);
  [[noreturn]] void Fail(const std::string& message) const;

  std::string command_;
  std::vector<Flag> flags_;
  std::vector<std::string> given_;
  std::vector<std::string> known_;
};

/// One `asl` command.
struct Command {
  std::string name;     ///< one or two words: "train", "bench sim"
  std::string summary;  ///< one line for `asl help`
  std::string usage;    ///< flags, shown on `asl <name> --help` and after a usage error
  std::function<int(Arguments&)> run;  ///< returns the process exit code
};

/// Adds a command; returns true so it can initialise a static.
bool RegisterCommand(Command command);
const std::vector<Command>& Commands();

/// Prints one JSON object on one line to stdout (the `--json` contract of every command).
void PrintJson(const nlohmann::json& object);

/// A progress bar with rate and ETA on stderr; silent unless stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar(std::string label, double total);
  /// Redraws at most ~10 times a second.
  void Update(double done, const std::string& detail = "");
  void Finish();

 private:
  std::string label_;
  double total_ = 1.0;
  bool enabled_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace asl::cli

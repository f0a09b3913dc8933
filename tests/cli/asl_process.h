#pragma once

// Running the built `asl` binary as a subprocess from the CLI tests: in a fresh folder, with
// stdout and stderr captured, to completion (RunAsl) or in the background (AslProcess).

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/atomic_file.h"

namespace asl::cli_test {

namespace fs = std::filesystem;

/// How a finished asl process ended, with what it printed.
struct Result {
  bool exited = false;  ///< false: killed by a signal
  int exit_code = -1;   ///< when exited
  int signal = 0;       ///< when killed
  std::string out;
  std::string err;
};

/// A fresh folder, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::random_device device;
    path_ = fs::temp_directory_path() /
            ("asl-cli-test-" + std::to_string(getpid()) + "-" + std::to_string(device()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  fs::path Write(const std::string& name, const std::string& bytes) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  /// Names of the entries in the folder (not recursive).
  std::set<std::string> Entries() const { return EntriesOf(path_); }

  /// Names of the entries in `folder` (not recursive).
  static std::set<std::string> EntriesOf(const fs::path& folder) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }

 private:
  fs::path path_;
};

/// `asl args...` started in `cwd` in the background, stdout and stderr going to
/// `cwd/.stdout` and `cwd/.stderr`. Wait() or Kill() it; the destructor kills it if still
/// running (a failed assertion must not leave a training process behind).
class AslProcess {
 public:
  AslProcess(const std::vector<std::string>& args, const fs::path& cwd)
      : out_path_(cwd / ".stdout"), err_path_(cwd / ".stderr") {
    std::vector<std::string> words = {ASL_BINARY};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      const int out = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0 || chdir(cwd.c_str()) != 0) _exit(127);
      dup2(out, 1);
      dup2(err, 2);
      execv(argv[0], argv.data());
      _exit(127);
    }
    if (pid_ < 0) ADD_FAILURE() << "could not fork: " << std::strerror(errno);
  }
  ~AslProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  AslProcess(const AslProcess&) = delete;
  AslProcess& operator=(const AslProcess&) = delete;

  /// True while the process has not ended (does not reap it).
  bool Running() const {
    if (pid_ <= 0) return false;
    siginfo_t info{};
    return waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == 0;
  }

  /// Waits for the end and collects the output.
  Result Wait() {
    Result result;
    int status = 0;
    if (pid_ <= 0 || waitpid(pid_, &status, 0) != pid_) {
      ADD_FAILURE() << "could not wait for " << ASL_BINARY << ": " << std::strerror(errno);
      pid_ = -1;
      return result;
    }
    pid_ = -1;
    result.exited = WIFEXITED(status);
    result.exit_code = result.exited ? WEXITSTATUS(status) : -1;
    result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    result.out = asl::ReadFile(out_path_);
    result.err = asl::ReadFile(err_path_);
    fs::remove(out_path_);
    fs::remove(err_path_);
    return result;
  }

  /// Sends `signal` and waits for the end.
  Result Kill(int signal) {
    if (pid_ > 0) ::kill(pid_, signal);
    return Wait();
  }

 private:
  fs::path out_path_, err_path_;
  pid_t pid_ = -1;
};

/// Runs `asl args...` in `cwd` to completion, capturing stdout and stderr.
inline Result RunAsl(const std::vector<std::string>& args, const fs::path& cwd) {
  AslProcess process(args, cwd);
  return process.Wait();
}

}  // namespace asl::cli_test

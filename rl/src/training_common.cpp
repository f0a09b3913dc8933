#include "training_common.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "common/assert.h"
#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::rl::internal {

void RunControl::Start(std::function<RunSummary()> run) {
  ASL_DEMAND(!thread_.joinable());
  error_ = nullptr;
  thread_ = std::thread([this, run = std::move(run)] {
    try {
      summary_ = run();
    } catch (...) {
      error_ = std::current_exception();
    }
  });
}

RunSummary RunControl::Wait() {
  if (thread_.joinable()) thread_.join();
  if (error_) {
    std::exception_ptr error = error_;
    error_ = nullptr;
    std::rethrow_exception(error);
  }
  return summary_;
}

void RunControl::Shutdown() {
  if (!thread_.joinable()) return;
  RequestStop();
  thread_.join();
}

void RunControl::Pause() {
  std::lock_guard lock(mutex_);
  pause_requested_ = true;
}

void RunControl::Continue() {
  {
    std::lock_guard lock(mutex_);
    pause_requested_ = false;
  }
  cv_.notify_all();
}

void RunControl::RequestStop() {
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
  }
  cv_.notify_all();
}

bool RunControl::paused() const {
  std::lock_guard lock(mutex_);
  return pause_requested_;
}

bool RunControl::CheckControl() {
  if (stop_requested_.load()) return true;
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return !pause_requested_ || stop_requested_.load(); });
  return stop_requested_.load();
}

void CheckResumeMatches(const Checkpoint& checkpoint, const NetworkInput& input, int num_envs,
                        const std::string& source) {
  const auto describe = [](const NetworkInput& in) {
    return std::to_string(in.channels) + "x" + std::to_string(in.height) + "x" +
           std::to_string(in.width) + " images with " + std::to_string(in.state_size) +
           " state values";
  };
  if (!(checkpoint.input == input)) {
    throw InputError(source + ": the checkpoint was trained on " + describe(checkpoint.input) +
                     ", these envs give " + describe(input) +
                     " (resume with the same world and observation options)");
  }
  if (checkpoint.env_rngs.size() != static_cast<size_t>(num_envs)) {
    throw InputError(source + ": rng.envs: has " + std::to_string(checkpoint.env_rngs.size()) +
                     " generators for " + std::to_string(num_envs) +
                     " envs (resume with the run's number of envs)");
  }
}

TransferFrames FramesOf(const Checkpoint& source, const ObservationSpec& spec,
                        const TrainerOptions& options) {
  const bool same_frames = source.env_channels == spec.channels &&
                           source.input.height == spec.height && source.input.width == spec.width;
  return {.channels_per_frame = same_frames ? spec.channels : 0,
          .source_frames = source.options.observation.frame_stack,
          .target_frames = options.observation.frame_stack};
}

std::string RngToText(const std::mt19937_64& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

void RngFromText(std::mt19937_64& rng, const std::string& text, const std::string& source) {
  std::istringstream in(text);
  in >> rng;
  if (!in) throw InputError(source + ": rng: malformed generator state (the file is damaged)");
}

bool KeepsCheckpointAt(const TrainerOptions& options, int64_t update) {
  const int keep = options.keep_checkpoint_every_updates;
  return keep > 0 && update > 0 && update % keep == 0;
}

void WriteRunCheckpoint(const TrainerOptions& options, int64_t update,
                        const Checkpoint& checkpoint) {
  if (options.run_dir.empty()) return;
  const std::filesystem::path folder(options.run_dir);
  SaveCheckpoint(folder / Trainer::kCheckpointFile, checkpoint);
  if (KeepsCheckpointAt(options, update)) {
    SaveCheckpoint(folder / ("checkpoint_u" + std::to_string(update) + ".ckpt"), checkpoint);
  }
}

uint64_t EnvSeed(uint64_t seed, int n) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<uint64_t>(n) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void TruncateCsv(const std::filesystem::path& path, const char* header, int column, int64_t limit) {
  std::string kept = std::string(header) + "\n";
  const auto field_count = [](const std::string& line) {
    return std::count(line.begin(), line.end(), ',') + 1;
  };
  const auto expected_fields = field_count(header);
  if (std::filesystem::exists(path)) {
    std::istringstream in(ReadFile(path));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      if (line.empty() || in.eof() || field_count(line) != expected_fields) continue;
      std::istringstream fields(line);
      std::string field;
      for (int i = 0; i <= column && std::getline(fields, field, ','); ++i) {
      }
      char* end = nullptr;
      const long long value = std::strtoll(field.c_str(), &end, 10);
      if (end != field.c_str() && *end == '\0' && value < limit) kept += line + "\n";
    }
  }
  WriteFileAtomically(path, kept);
}

// Removes "<file>.tmp.*", the temporaries of WriteFileAtomically that a run killed mid-write
// leaves behind (the file itself is then still the previous complete version).
void RemoveStaleTemporaries(const std::filesystem::path& folder, const char* file) {
  const std::string prefix = std::string(file) + ".tmp.";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) {
      std::filesystem::remove(entry.path(), error);
    }
  }
}

std::vector<std::string> FreshTensors(const TransferOptions& transfer) {
  std::vector<std::string> fresh = transfer.fresh_tensors;
  if (transfer.reset_log_std) fresh.push_back("net.log_std");
  return fresh;
}

}  // namespace asl::rl::internal

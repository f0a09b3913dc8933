#pragma once

// Private: the pieces of a training run that do not depend on the algorithm (start / pause /
// stop on a thread, the resume check, RNG state as text, per-env seeds, CSV truncation and
// stale temporaries on resume). Used by both trainers.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "rl/checkpoint.h"
#include "rl/trainer.h"

namespace asl::rl::internal {

/// A training loop's controls: it runs on the caller's thread or, after Start(), on its own;
/// Pause / Continue / RequestStop come from any thread, and the loop calls CheckControl()
/// between steps. The owner's destructor calls Shutdown() before the state the loop uses goes
/// (RunControl's own destructor does it too, as a last resort).
class RunControl {
 public:
  RunControl() = default;
  ~RunControl() { Shutdown(); }
  RunControl(const RunControl&) = delete;
  RunControl& operator=(const RunControl&) = delete;

  /// Runs `run` on a new thread. @pre not started (or waited for) already.
  void Start(std::function<RunSummary()> run);
  /// Joins the thread of Start() and returns what `run` returned; rethrows its exception.
  RunSummary Wait();
  /// RequestStop() and join, without rethrowing (destructors).
  void Shutdown();
  bool started() const { return thread_.joinable(); }

  void Pause();        ///< CheckControl() then waits (thread-safe)
  void Continue();     ///< undoes Pause() (thread-safe)
  void RequestStop();  ///< thread-safe; also wakes a paused loop
  bool paused() const;

  /// For the loop: waits while paused; true when a stop was requested.
  bool CheckControl();

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool pause_requested_ = false;  ///< guarded by mutex_
  std::atomic<bool> stop_requested_{false};
  std::thread thread_;
  RunSummary summary_;  ///< of the thread's run, read after the join
  std::exception_ptr error_;
};

/// Refuses to resume from `checkpoint` (read from `source`) with envs that give `input` or
/// with another number of envs. @throws InputError naming the file, what differs and the fix.
void CheckResumeMatches(const Checkpoint& checkpoint, const NetworkInput& input, int num_envs,
                        const std::string& source);

/// The frames of a transfer from `source` to a network for envs of `spec` under `options`;
/// channels_per_frame is 0 (no inflation) when the two envs' frames differ.
TransferFrames FramesOf(const Checkpoint& source, const ObservationSpec& spec,
                        const TrainerOptions& options);

/// The generator's state as text (operator<<), for checkpoints.
std::string RngToText(const std::mt19937_64& rng);
/// The inverse. @throws InputError "<source>: rng: ..." for a malformed state.
void RngFromText(std::mt19937_64& rng, const std::string& text, const std::string& source);

/// Whether the checkpoint of `update` is one to keep (options.keep_checkpoint_every_updates).
bool KeepsCheckpointAt(const TrainerOptions& options, int64_t update);

/// Writes `checkpoint` to run_dir/checkpoint.ckpt and, when KeepsCheckpointAt(update), also to
/// run_dir/checkpoint_u<update>.ckpt (both atomically). Nothing when options.run_dir is empty.
void WriteRunCheckpoint(const TrainerOptions& options, int64_t update,
                        const Checkpoint& checkpoint);

/// A seed for env n's episode-seed generator, decorrelated from the run seed (splitmix64).
uint64_t EnvSeed(uint64_t seed, int n);

/// Keeps `header` and the rows of the CSV file whose integer column `column` is below `limit`
/// (resume: drop the rows written after the checkpoint), rewritten atomically; a missing file
/// becomes the header alone. A row with fewer fields than the header, or without its newline,
/// is the partial last write of a killed run and is dropped too.
void TruncateCsv(const std::filesystem::path& path, const char* header, int column, int64_t limit);

/// Removes "<file>.tmp.*" in `folder`: the temporaries of WriteFileAtomically that a run killed
/// mid-write leaves behind (the file itself is then still the previous complete version).
void RemoveStaleTemporaries(const std::filesystem::path& folder, const char* file);

/// What a fine-tuning keeps at its fresh initialisation (the `fresh` of the agents'
/// TransferFrom): transfer.fresh_tensors, and "net.log_std" when transfer.reset_log_std.
std::vector<std::string> FreshTensors(const TransferOptions& transfer);

}  // namespace asl::rl::internal

// Crash safety of `asl train`: a run killed with SIGKILL in the middle of its work resumes with
// `--resume`, and the curve continues from the last checkpoint with only the updates since then
// lost (dropped, never duplicated), no corrupt or stray file, and the requested total reached.
// A damaged checkpoint is refused on resume and leaves the run folder as it was. SIGINT and
// SIGTERM stop a run cleanly: a checkpoint of the last update, and the exit status a shell
// gives a process the signal ended (128 + its number).
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "rl/checkpoint.h"

#include "asl_process.h"

namespace {

namespace fs = std::filesystem;
using asl::cli_test::AslProcess;
using asl::cli_test::Result;
using asl::cli_test::RunAsl;
using asl::cli_test::TempDir;
using testing::AllOf;
using testing::HasSubstr;

const fs::path kSimpleWorld = fs::path(ASL_SOURCE_DIR) / "assets" / "worlds" / "simple.json";

// A small, quick run: 2 envs × 16 steps = 32 env steps per update, 48×36 camera, a tiny net.
constexpr int64_t kStepsPerUpdate = 2 * 16;
constexpr int64_t kTotalSteps = 40 * kStepsPerUpdate - 10;  // not a multiple: ends at update 40
const char* const kConfig = R"({
  "actor_threads": 1, "learner_threads": 1,
  "ppo": {"rollout_length": 16, "minibatch_size": 16, "num_minibatches": 2},
  "network": {"conv1_channels": 8, "conv2_channels": 8, "conv3_channels": 8, "key_size": 8,
              "relational_mlp_hidden": 16, "hidden_sizes": [16, 16]}
})";

const std::set<std::string> kRunFiles = {"checkpoint.ckpt", "episodes.csv", "updates.csv",
                                         "run.json"};

// `asl train` for the small run in a folder holding kConfig as config.json, its checkpoint
// written every `checkpoint_every` updates.
std::vector<std::string> SmallRunArgs(int checkpoint_every) {
  return {"train",
          "--world",
          kSimpleWorld.string(),
          "--steps",
          std::to_string(kTotalSteps),
          "--out",
          "run",
          "--checkpoint-every",
          std::to_string(checkpoint_every),
          "--envs",
          "2",
          "--seed",
          "3",
          "--camera",
          "48x36",
          "--max-steps",
          "30",
          "--config",
          "config.json",
          "--json"};
}

// `asl train` resuming the small run to its end.
const std::vector<std::string> kResumeArgs = {"train", "--out", "run", "--resume", "--json"};

// The complete data rows of a CSV (the header and a last line without its newline left out).
std::vector<std::string> Rows(const fs::path& path) {
  std::vector<std::string> rows;
  if (!fs::exists(path)) return rows;
  std::istringstream in(asl::ReadFile(path));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (!in.eof()) rows.push_back(line);
  }
  return rows;
}

// Field `column` of a CSV row, as an integer.
int64_t Field(const std::string& row, int column) {
  std::istringstream fields(row);
  std::string field;
  for (int i = 0; i <= column; ++i) std::getline(fields, field, ',');
  return std::stoll(field);
}

// Polls `path` until it has at least `rows` complete rows, or the process ends. True when the
// rows are there and the process still runs.
bool WaitForRows(const AslProcess& process, const fs::path& path, size_t rows) {
  while (process.Running()) {
    if (Rows(path).size() >= rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// What a run folder held right after a kill.
struct Killed {
  int64_t checkpoint_updates = 0;  // progress in checkpoint.ckpt
  std::vector<std::string> updates, episodes;
};

// Starts or resumes the run in `dir/run`, kills it with SIGKILL once updates.csv has `rows`
// rows, and checks what is left: a checkpoint that loads (its CRC is valid) at the last or the
// last-but-one written update, and nothing but the run's files and, possibly, the temporary of
// an atomic write that was cut (which a resume removes).
Killed StartAndKill(const std::vector<std::string>& args, const TempDir& dir, size_t rows) {
  const fs::path run = dir.path() / "run";
  Killed killed;
  AslProcess process(args, dir.path());
  const bool reached = WaitForRows(process, run / "updates.csv", rows);
  const Result r = process.Kill(SIGKILL);
  EXPECT_TRUE(reached) << "the run ended before it had " << rows << " updates (exit " << r.exit_code
                       << "): " << r.err;
  EXPECT_FALSE(r.exited) << "the run finished before the kill: make it longer";
  EXPECT_EQ(r.signal, SIGKILL);

  for (const std::string& name : TempDir::EntriesOf(run)) {
    EXPECT_TRUE(kRunFiles.count(name) == 1 || name.find(".tmp.") != std::string::npos)
        << "unexpected file in the run folder after the kill: " << name;
  }
  killed.updates = Rows(run / "updates.csv");
  killed.episodes = Rows(run / "episodes.csv");
  try {
    const asl::rl::Checkpoint checkpoint = asl::rl::LoadCheckpoint(run / "checkpoint.ckpt");
    killed.checkpoint_updates = checkpoint.progress.updates;
    EXPECT_EQ(checkpoint.progress.env_steps, checkpoint.progress.updates * kStepsPerUpdate);
  } catch (const std::exception& error) {
    ADD_FAILURE() << "the checkpoint left by the kill does not load: " << error.what();
  }
  // the checkpoint follows its update's CSV row: at most that one row is ahead of it
  const auto written = static_cast<int64_t>(killed.updates.size());
  EXPECT_GE(written, static_cast<int64_t>(rows));
  EXPECT_GE(killed.checkpoint_updates, written - 1);
  EXPECT_LE(killed.checkpoint_updates, written);
  return killed;
}

// A copy of the run folder with its checkpoint damaged by `damage` must be refused on resume
// with `message`, leaving every file of the copy byte for byte as it was.
template <typename Damage, typename Matcher>
void ExpectDamagedResumeRefused(const TempDir& dir, const std::string& name, Damage damage,
                                const Matcher& message) {
  const fs::path copy = dir.path() / name;
  fs::copy(dir.path() / "run", copy, fs::copy_options::recursive);
  std::string bytes = asl::ReadFile(copy / "checkpoint.ckpt");
  damage(bytes);
  asl::WriteFileAtomically(copy / "checkpoint.ckpt", bytes);
  std::vector<std::string> before;
  for (const std::string& file : kRunFiles) before.push_back(asl::ReadFile(copy / file));
  const std::set<std::string> entries = TempDir::EntriesOf(copy);

  const Result r = RunAsl({"train", "--out", name, "--resume"}, dir.path());
  EXPECT_TRUE(r.exited) << "killed by signal " << r.signal << ": " << r.err;
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, message);
  EXPECT_EQ(TempDir::EntriesOf(copy), entries);
  size_t i = 0;
  for (const std::string& file : kRunFiles) {
    EXPECT_EQ(asl::ReadFile(copy / file), before[i++]) << name << ": " << file << " was changed";
  }
}

TEST(CrashSafetyTest, KilledRunResumesAndTheCurveContinues) {
  const TempDir dir;
  dir.Write("config.json", kConfig);
  const std::vector<std::string> start = SmallRunArgs(1);

  // 1. kill the fresh run after its third update
  const Killed first = StartAndKill(start, dir, 3);
  ASSERT_FALSE(HasFailure());

  // 2. a truncated or bit-flipped checkpoint is refused, and nothing in the folder changes
  ExpectDamagedResumeRefused(
      dir, "run_truncated", [](std::string& bytes) { bytes.resize(bytes.size() * 2 / 3); },
      AllOf(HasSubstr("run_truncated/checkpoint.ckpt"), HasSubstr("truncated")));
  ExpectDamagedResumeRefused(
      dir, "run_flipped", [](std::string& bytes) { bytes[bytes.size() - 100] ^= 0x10; },
      AllOf(HasSubstr("run_flipped/checkpoint.ckpt"), HasSubstr("checksum")));

  // 3. resume, and kill again three updates past the checkpoint
  const Killed second =
      StartAndKill(kResumeArgs, dir, static_cast<size_t>(first.checkpoint_updates) + 3);
  ASSERT_FALSE(HasFailure());
  EXPECT_GT(second.checkpoint_updates, first.checkpoint_updates);

  // 4. resume to the end
  const Result done = RunAsl(kResumeArgs, dir.path());
  ASSERT_TRUE(done.exited && done.exit_code == 0) << done.err;
  const nlohmann::json summary = nlohmann::json::parse(done.out);
  EXPECT_TRUE(summary.at("resumed").get<bool>());
  EXPECT_FALSE(summary.at("stopped").get<bool>());
  const auto env_steps = summary.at("env_steps").get<int64_t>();
  const auto updates = summary.at("updates").get<int64_t>();
  EXPECT_GE(env_steps, kTotalSteps);
  EXPECT_LT(env_steps, kTotalSteps + kStepsPerUpdate) << "more than one rollout past the total";
  EXPECT_EQ(env_steps, updates * kStepsPerUpdate);

  // the run folder holds its files and nothing else, and the checkpoint is the last update
  const fs::path run = dir.path() / "run";
  EXPECT_EQ(TempDir::EntriesOf(run), kRunFiles);
  EXPECT_EQ(asl::rl::LoadCheckpoint(run / "checkpoint.ckpt").progress.updates, updates);

  // updates.csv: 1..updates, each once, with the steps of that many rollouts; the rows up to
  // each kill's checkpoint are those written before that kill, unchanged
  const std::vector<std::string> final_updates = Rows(run / "updates.csv");
  ASSERT_EQ(static_cast<int64_t>(final_updates.size()), updates);
  for (size_t i = 0; i < final_updates.size(); ++i) {
    EXPECT_EQ(Field(final_updates[i], 0), static_cast<int64_t>(i) + 1) << final_updates[i];
    EXPECT_EQ(Field(final_updates[i], 1), static_cast<int64_t>(i + 1) * kStepsPerUpdate);
  }
  for (const Killed* killed : {&first, &second}) {
    for (int64_t i = 0; i < killed->checkpoint_updates; ++i) {
      EXPECT_EQ(final_updates[i], killed->updates[i]) << "update " << i + 1 << " was rewritten";
    }
  }
  EXPECT_EQ(Field(final_updates.back(), 1), env_steps);

  // episodes.csv: numbered 0, 1, ... without gap or duplicate, updates non-decreasing; the
  // episodes finished before each kill's checkpoint are kept as they were
  const std::vector<std::string> final_episodes = Rows(run / "episodes.csv");
  ASSERT_FALSE(final_episodes.empty());
  EXPECT_EQ(static_cast<int64_t>(final_episodes.size()), summary.at("episodes").get<int64_t>());
  for (size_t i = 0; i < final_episodes.size(); ++i) {
    EXPECT_EQ(Field(final_episodes[i], 0), static_cast<int64_t>(i)) << final_episodes[i];
    if (i > 0) {
      EXPECT_GE(Field(final_episodes[i], 2), Field(final_episodes[i - 1], 2));
    }
  }
  for (const Killed* killed : {&first, &second}) {
    size_t kept = 0;
    for (const std::string& row : killed->episodes) {
      if (Field(row, 2) >= killed->checkpoint_updates) break;
      ASSERT_LT(kept, final_episodes.size());
      EXPECT_EQ(final_episodes[kept], row) << "episode " << kept << " was rewritten";
      ++kept;
    }
  }
}

TEST(CrashSafetyTest, InterruptedRunStopsWithItsLastUpdateCheckpointedAndExitStatus128PlusSignal) {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal_number == SIGINT ? "SIGINT" : "SIGTERM");
    const TempDir dir;
    dir.Write("config.json", kConfig);
    // checkpoints every 1000 updates: the one found after the stop is the stop's own
    AslProcess process(SmallRunArgs(1000), dir.path());
    const fs::path run = dir.path() / "run";
    ASSERT_TRUE(WaitForRows(process, run / "updates.csv", 3)) << "the run ended too soon";
    const Result r = process.Kill(signal_number);
    ASSERT_TRUE(r.exited) << "ended by signal " << r.signal
                          << " instead of a clean stop: " << r.err;
    EXPECT_EQ(r.exit_code, 128 + signal_number);
    const nlohmann::json summary = nlohmann::json::parse(r.out);
    EXPECT_TRUE(summary.at("stopped").get<bool>());
    const auto updates = summary.at("updates").get<int64_t>();
    EXPECT_GE(updates, 3);
    EXPECT_LT(updates, 40) << "the run went to its end instead of stopping";
    EXPECT_EQ(static_cast<int64_t>(Rows(run / "updates.csv").size()), updates);
    EXPECT_EQ(asl::rl::LoadCheckpoint(run / "checkpoint.ckpt").progress.updates, updates);
    EXPECT_EQ(TempDir::EntriesOf(run), kRunFiles);

    const Result done = RunAsl(kResumeArgs, dir.path());
    ASSERT_TRUE(done.exited && done.exit_code == 0) << done.err;
    EXPECT_FALSE(nlohmann::json::parse(done.out).at("stopped").get<bool>());
  }
}

}  // namespace

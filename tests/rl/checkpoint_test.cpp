#include "rl/checkpoint.h"

#include <filesystem>
#include <fstream>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"

#include "agent.h"

namespace asl::rl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const NetworkInput kInput{.channels = 3, .height = 36, .width = 48, .state_size = 2};

NetworkOptions SmallNetwork(Algo algo) {
  NetworkOptions n;
  n.algo = algo;
  n.hidden_sizes = {32, 16};
  return n;
}

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("asl_rl_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct Batch {
  std::vector<float> images, states;
};

Batch RandomBatch(int batch, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Batch b;
  b.images.resize(static_cast<size_t>(batch) * kInput.channels * kInput.height * kInput.width);
  b.states.resize(static_cast<size_t>(batch) * kInput.state_size);
  for (float& x : b.images) x = u(rng);
  for (float& x : b.states) x = u(rng);
  return b;
}

Checkpoint MakeCheckpoint(const internal::Agent& agent) {
  Checkpoint c;
  c.options.network = SmallNetwork(Algo::kRppo);
  c.input = kInput;
  c.env_channels = 3;
  c.progress = {.updates = 3, .env_steps = 300, .episodes = 5, .elapsed_s = 1.5};
  std::mt19937_64 rng(9);
  std::ostringstream text;
  text << rng;
  c.trainer_rng = text.str();
  c.env_rngs = {text.str()};
  c.tensors = agent.ExportTensors(true);
  return c;
}

TEST(CheckpointTest, RoundTripGivesIdenticalOutputs) {
  const auto dir = TempDir("ckpt_roundtrip");
  internal::Agent a(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 1);
  Checkpoint written = MakeCheckpoint(a);
  written.transfer = {.copied = 2,
                      .skipped = 1,
                      .copied_names = {"net.conv1.weight", "net.conv1.bias"},
                      .skipped_names = {"net.actor.0.weight (shape)"},
                      .inflated_names = {"net.conv1.weight"}};
  written.env = {{"camera_horizontal_fov_deg", 87.0}, {"use_depth", true}};
  SaveCheckpoint(dir / "a.ckpt", written);
  const Checkpoint read = LoadCheckpoint(dir / "a.ckpt");
  EXPECT_EQ(read.env, written.env);
  EXPECT_EQ(read.transfer.copied, 2);
  EXPECT_EQ(read.transfer.skipped, 1);
  EXPECT_EQ(read.transfer.copied_names, written.transfer.copied_names);
  EXPECT_EQ(read.transfer.skipped_names, written.transfer.skipped_names);
  EXPECT_EQ(read.transfer.inflated_names, written.transfer.inflated_names);
  EXPECT_EQ(read.progress.env_steps, 300);
  EXPECT_EQ(read.progress.episodes, 5);
  EXPECT_EQ(read.input, kInput);
  EXPECT_EQ(read.trainer_rng, written.trainer_rng);
  ASSERT_EQ(read.tensors.size(), written.tensors.size());

  // a differently initialised agent given the tensors computes the same outputs, bit for bit
  internal::Agent b(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 2);
  const Batch batch = RandomBatch(5, 3);
  std::vector<float> mean_a(10), mean_b(10), value_a(5), value_b(5);
  a.Act(batch.images.data(), batch.states.data(), 5, mean_a.data(), value_a.data());
  b.Act(batch.images.data(), batch.states.data(), 5, mean_b.data(), value_b.data());
  EXPECT_NE(value_a, value_b);  // the test can fail: different seeds differ before loading
  b.ImportTensors(read.tensors, "a.ckpt");
  b.Act(batch.images.data(), batch.states.data(), 5, mean_b.data(), value_b.data());
  EXPECT_EQ(mean_a, mean_b);
  EXPECT_EQ(value_a, value_b);
  EXPECT_EQ(b.log_std(), a.log_std());

  // without an env (a file written before checkpoints recorded it) the file says nothing
  Checkpoint no_env = MakeCheckpoint(a);
  SaveCheckpoint(dir / "b.ckpt", no_env);
  EXPECT_TRUE(LoadCheckpoint(dir / "b.ckpt").env.is_null());
}

TEST(CheckpointTest, MismatchingTensorIsNamed) {
  const auto dir = TempDir("ckpt_mismatch");
  internal::Agent ppo(SmallNetwork(Algo::kPpo), PpoOptions{}, kInput, 1);
  internal::Agent rppo(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 1);
  EXPECT_THAT([&] { rppo.ImportTensors(ppo.ExportTensors(false), "ppo.ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("ppo.ckpt: tensor 'net.")));
  NetworkInput wider = kInput;
  wider.state_size = 3;
  internal::Agent other(SmallNetwork(Algo::kRppo), PpoOptions{}, wider, 1);
  EXPECT_THAT([&] { rppo.ImportTensors(other.ExportTensors(false), "w.ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("tensor 'net.actor.0.weight' has shape [32, ")));
}

TEST(CheckpointTest, DamagedFilesAreRejectedWithTheFileName) {
  const auto dir = TempDir("ckpt_damaged");
  internal::Agent a(SmallNetwork(Algo::kPpo), PpoOptions{}, kInput, 1);
  SaveCheckpoint(dir / "good.ckpt", MakeCheckpoint(a));
  std::string bytes = ReadFile(dir / "good.ckpt");

  // one flipped byte in the tensor data
  std::string flipped = bytes;
  flipped[flipped.size() - 10] ^= 0x40;
  WriteFileAtomically(dir / "flipped.ckpt", flipped);
  EXPECT_THAT([&] { LoadCheckpoint(dir / "flipped.ckpt"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("flipped.ckpt"), HasSubstr("checksum"))));

  // cut short
  WriteFileAtomically(dir / "short.ckpt", bytes.substr(0, bytes.size() / 2));
  EXPECT_THAT([&] { LoadCheckpoint(dir / "short.ckpt"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("short.ckpt"), HasSubstr("truncated"))));

  // not a checkpoint at all
  WriteFileAtomically(dir / "world.json", "{\"walls\": []}\n");
  EXPECT_THAT([&] { LoadCheckpoint(dir / "world.json"); },
              ThrowsMessage<InputError>(HasSubstr("not an Active SLAM Studio RL checkpoint")));
  EXPECT_THAT([&] { LoadCheckpoint(dir / "missing.ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("missing.ckpt")));
}

}  // namespace
}  // namespace asl::rl

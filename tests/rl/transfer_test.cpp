#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "rl/checkpoint.h"

#include "agent.h"

namespace asl::rl {
namespace {

const NetworkInput kInput{.channels = 3, .height = 36, .width = 48, .state_size = 2};

std::map<std::string, NamedTensor> ByName(const std::vector<NamedTensor>& tensors) {
  std::map<std::string, NamedTensor> out;
  for (const NamedTensor& t : tensors) out[t.name] = t;
  return out;
}

// A ppo source and an rppo target of these options share all but the relational block and the
// first layer of each head.
NetworkOptions SmallNetwork(Algo algo) {
  NetworkOptions options;
  options.algo = algo;
  options.hidden_sizes = {32, 16};
  return options;
}

// `tensors` with the log-std a long training run narrows the action noise to (-1.25 and -0.75,
// against the initial -0.5)
std::vector<NamedTensor> WithNarrowedLogStd(std::vector<NamedTensor> tensors) {
  for (NamedTensor& t : tensors) {
    if (t.name == "net.log_std") t.values = {-1.25f, -0.75f};
  }
  return tensors;
}

TEST(TransferTest, CopiesExactlyTheTensorsWithMatchingNameAndShape) {
  internal::Agent source(SmallNetwork(Algo::kPpo), PpoOptions{}, kInput, 1);
  internal::Agent target(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 2);
  const auto before = ByName(target.ExportTensors(false));
  const auto from = ByName(source.ExportTensors(false));

  const TransferReport report = target.TransferFrom(source.ExportTensors(false));
  const auto after = ByName(target.ExportTensors(false));

  // expected, worked out by hand: the trunk, the heads except the first layer's weights (their
  // input is wider after the relational block; the biases keep their shape), log_std
  const std::set<std::string> expected = {"net.conv1.weight",
                                          "net.conv1.bias",
                                          "net.conv2.weight",
                                          "net.conv2.bias",
                                          "net.conv3_depthwise.weight",
                                          "net.conv3_depthwise.bias",
                                          "net.conv3_pointwise.weight",
                                          "net.conv3_pointwise.bias",
                                          "net.actor.0.bias",
                                          "net.critic.0.bias",
                                          "net.actor.2.weight",
                                          "net.actor.2.bias",
                                          "net.actor.4.weight",
                                          "net.actor.4.bias",
                                          "net.critic.2.weight",
                                          "net.critic.2.bias",
                                          "net.critic.4.weight",
                                          "net.critic.4.bias",
                                          "net.log_std"};
  EXPECT_EQ(std::set<std::string>(report.copied_names.begin(), report.copied_names.end()),
            expected);
  EXPECT_EQ(report.copied, static_cast<int>(expected.size()));
  EXPECT_EQ(report.copied + report.skipped, static_cast<int>(after.size()));
  for (const auto& [name, tensor] : after) {
    if (expected.count(name)) {
      EXPECT_EQ(tensor.values, from.at(name).values) << name;
    } else {
      EXPECT_EQ(tensor.values, before.at(name).values) << name << " must keep its init";
    }
  }
  // the optimiser starts afresh
  for (const NamedTensor& t : target.ExportTensors(true)) {
    if (t.name.rfind("adam.", 0) != 0) continue;
    EXPECT_TRUE(std::all_of(t.values.begin(), t.values.end(), [](float v) { return v == 0; }))
        << t.name;
  }
}

TEST(TransferTest, SourceWeightBlendsEachCopiedTensorWithItsFreshInitialisation) {
  internal::Agent source(SmallNetwork(Algo::kPpo), PpoOptions{}, kInput, 1);
  internal::Agent target(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 2);
  // a log-std unlike the target's initial one, so that a blend of it would show
  const std::vector<NamedTensor> from_tensors = WithNarrowedLogStd(source.ExportTensors(false));
  const auto before = ByName(target.ExportTensors(false));
  const auto from = ByName(from_tensors);
  constexpr double kSourceWeight = 0.8;

  const TransferReport report = target.TransferFrom(from_tensors, {}, kSourceWeight);
  const auto after = ByName(target.ExportTensors(false));

  const std::set<std::string> copied(report.copied_names.begin(), report.copied_names.end());
  ASSERT_EQ(copied.size(), 19u);  // as in the plain copy above
  int blended_weights = 0;
  for (const auto& [name, tensor] : after) {
    if (name == "net.log_std") {
      EXPECT_EQ(tensor.values, from.at(name).values) << "the log-std is copied as it is";
    } else if (copied.count(name)) {
      const std::vector<float>& s = from.at(name).values;
      const std::vector<float>& b = before.at(name).values;
      ASSERT_EQ(tensor.values.size(), s.size()) << name;
      for (size_t k = 0; k < s.size(); ++k) {
        const double expected = kSourceWeight * s[k] + (1.0 - kSourceWeight) * b[k];
        ASSERT_NEAR(tensor.values[k], expected, 1e-6 * (1.0 + std::abs(expected)))
            << name << "[" << k << "]";
      }
      // the fresh weights are not zero, so a weight tensor really moved off the source's values
      if (name.find(".weight") != std::string::npos) {
        EXPECT_NE(tensor.values, s) << name;
        ++blended_weights;
      }
    } else {
      EXPECT_EQ(tensor.values, before.at(name).values) << name << " must keep its init";
    }
  }
  EXPECT_GE(blended_weights, 8);
}

TEST(TransferTest, AResetLogStdKeepsTheTargetsInitialOneAndCopiesTheRest) {
  internal::Agent source(SmallNetwork(Algo::kPpo), PpoOptions{}, kInput, 1);
  internal::Agent target(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 2);
  const std::vector<NamedTensor> from_tensors = WithNarrowedLogStd(source.ExportTensors(false));
  const auto before = ByName(target.ExportTensors(false));
  const auto from = ByName(from_tensors);

  const TransferReport report =
      target.TransferFrom(from_tensors, {}, /*source_weight=*/1.0, /*fresh=*/{"net.log_std"});
  const auto after = ByName(target.ExportTensors(false));

  const std::set<std::string> copied(report.copied_names.begin(), report.copied_names.end());
  // the plain copy's 19 tensors (the test above) but the log-std
  EXPECT_EQ(copied.size(), 18u);
  EXPECT_FALSE(copied.count("net.log_std"));
  EXPECT_THAT(report.skipped_names, testing::Contains("net.log_std (kept its initialisation)"));
  // the network's initial_log_std (-0.5) in every action dimension, not the source's
  EXPECT_EQ(after.at("net.log_std").values, (std::vector<float>{-0.5f, -0.5f}));
  EXPECT_EQ(after.at("net.log_std").values, before.at("net.log_std").values);
  for (const std::string& name : copied) {
    EXPECT_EQ(after.at(name).values, from.at(name).values) << name << " is copied as it is";
  }
}

TEST(TransferTest, AFreshActorOutputLayerKeepsItsInitialisationAndDrivesStraightAhead) {
  internal::Agent source(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 1);
  internal::Agent target(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 2);
  // a source whose actor has learned to turn: its output bias pushes ω's mean to 0.8
  std::vector<NamedTensor> from_tensors = source.ExportTensors(false);
  for (NamedTensor& t : from_tensors) {
    if (t.name == "net.actor.4.bias") t.values = {0.1f, 0.8f};
  }
  const auto before = ByName(target.ExportTensors(false));
  const auto from = ByName(from_tensors);

  const TransferReport report = target.TransferFrom(from_tensors, {}, 1.0, {"net.actor.4"});
  const auto after = ByName(target.ExportTensors(false));

  // the module's name keeps both its tensors; every other tensor of the same network is copied
  const std::set<std::string> fresh = {"net.actor.4.weight", "net.actor.4.bias"};
  EXPECT_EQ(report.skipped, 2) << ::testing::PrintToString(report.skipped_names);
  EXPECT_THAT(report.skipped_names,
              testing::Contains("net.actor.4.bias (kept its initialisation)"));
  EXPECT_EQ(report.copied + report.skipped, static_cast<int>(after.size()));
  for (const auto& [name, tensor] : after) {
    if (fresh.count(name)) {
      EXPECT_EQ(tensor.values, before.at(name).values) << name << " must keep its init";
    } else {
      EXPECT_EQ(tensor.values, from.at(name).values) << name << " is copied as it is";
    }
  }

  // the fresh output layer (orthogonal, gain 0.01, zero bias) gives action means near 0 on any
  // image: the policy drives straight ahead at the mean speed, not as the source steered
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> image(3 * 36 * 48), state = {0.3f, -0.2f};
  for (float& v : image) v = unit(rng);
  std::array<float, 2> source_mean{}, target_mean{};
  float source_value = 0, target_value = 0;
  internal::Agent turning(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 3);
  turning.TransferFrom(from_tensors);
  turning.Act(image.data(), state.data(), 1, source_mean.data(), &source_value);
  target.Act(image.data(), state.data(), 1, target_mean.data(), &target_value);
  EXPECT_NEAR(source_mean[1], 0.8f, 0.1f);
  EXPECT_NEAR(target_mean[0], 0.0f, 0.05f);
  EXPECT_NEAR(target_mean[1], 0.0f, 0.05f);
  // the critic is copied: the same value as the source's
  EXPECT_NEAR(target_value, source_value, 1e-5);

  // "net.actor" keeps the whole actor MLP; a name that is no tensor nor module is refused,
  // with the modules there are
  internal::Agent whole(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 4);
  EXPECT_EQ(whole.TransferFrom(from_tensors, {}, 1.0, {"net.actor"}).skipped, 6);
  internal::Agent typo(SmallNetwork(Algo::kRppo), PpoOptions{}, kInput, 5);
  EXPECT_THAT([&] { typo.TransferFrom(from_tensors, {}, 1.0, {"net.actr.4"}); },
              testing::ThrowsMessage<InputError>(testing::AllOf(
                  testing::HasSubstr("transfer.fresh_tensors: 'net.actr.4' names no tensor"),
                  testing::HasSubstr("net.actor.4"), testing::HasSubstr("net.critic.4"))));
  // a prefix is a whole module name: "net.actor.4" is not "net.actor.40", nor "net.act" "net.actor"
  EXPECT_THROW(typo.TransferFrom(from_tensors, {}, 1.0, {"net.act"}), InputError);
}

TEST(TransferTest, InflatesTheFirstConvolutionOntoTheNewestOfMoreStackedFrames) {
  NetworkOptions options;
  options.hidden_sizes = {32, 16};
  // the source sees one RGB frame; the target two (oldest first along the channels)
  const NetworkInput two_frames{.channels = 6, .height = 36, .width = 48, .state_size = 2};
  internal::Agent source(options, PpoOptions{}, kInput, 1);
  internal::Agent target(options, PpoOptions{}, two_frames, 2);

  const TransferReport report =
      target.TransferFrom(source.ExportTensors(false),
                          {.channels_per_frame = 3, .source_frames = 1, .target_frames = 2});
  EXPECT_EQ(report.inflated_names, std::vector<std::string>{"net.conv1.weight"});
  EXPECT_EQ(report.skipped, 0) << ::testing::PrintToString(report.skipped_names);
  const NamedTensor from = ByName(source.ExportTensors(false)).at("net.conv1.weight");
  const NamedTensor to = ByName(target.ExportTensors(false)).at("net.conv1.weight");
  ASSERT_EQ(to.shape, (std::vector<int64_t>{from.shape[0], 6, from.shape[2], from.shape[3]}));
  const int64_t kernel = from.shape[2] * from.shape[3];
  for (int64_t o = 0; o < from.shape[0]; ++o) {
    for (int64_t k = 0; k < 3 * kernel; ++k) {
      EXPECT_EQ(to.values[o * 6 * kernel + k], 0.0f) << "older frame, output " << o;
      EXPECT_EQ(to.values[o * 6 * kernel + 3 * kernel + k], from.values[o * 3 * kernel + k])
          << "newest frame, output " << o;
    }
  }

  // so the target acts as the source did on the newest frame, whatever the older frame holds
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const size_t frame = 3 * 36 * 48;
  std::vector<float> stacked(2 * frame), state = {0.3f, -0.2f};
  for (float& v : stacked) v = unit(rng);
  const std::vector<float> newest(stacked.begin() + frame, stacked.end());
  std::array<float, 2> source_mean{}, target_mean{};
  float source_value = 0, target_value = 0;
  source.Act(newest.data(), state.data(), 1, source_mean.data(), &source_value);
  target.Act(stacked.data(), state.data(), 1, target_mean.data(), &target_value);
  EXPECT_NEAR(target_mean[0], source_mean[0], 1e-5);
  EXPECT_NEAR(target_mean[1], source_mean[1], 1e-5);
  EXPECT_NEAR(target_value, source_value, 1e-5);

  // without the frame layout the shapes just differ: nothing is guessed
  internal::Agent unknown(options, PpoOptions{}, two_frames, 3);
  const TransferReport plain = unknown.TransferFrom(source.ExportTensors(false));
  EXPECT_TRUE(plain.inflated_names.empty());
  EXPECT_EQ(plain.skipped, 1);
}

}  // namespace
}  // namespace asl::rl

#include <algorithm>
#include <map>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

TEST(TransferTest, CopiesExactlyTheTensorsWithMatchingNameAndShape) {
  NetworkOptions source_options;
  source_options.algo = Algo::kPpo;
  source_options.hidden_sizes = {32, 16};
  NetworkOptions target_options = source_options;
  target_options.algo = Algo::kRppo;
  internal::Agent source(source_options, PpoOptions{}, kInput, 1);
  internal::Agent target(target_options, PpoOptions{}, kInput, 2);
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

}  // namespace
}  // namespace asl::rl

#include "rl/options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace asl::rl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(OptionsTest, JsonRoundTripKeepsEveryField) {
  TrainerOptions o;
  o.seed = 42;
  o.total_steps = 1234;
  o.network.algo = Algo::kConv;
  o.network.reduction = EntityReduction::kMaxPool;
  o.network.hidden_sizes = {64, 32, 16};
  o.observation.frame_stack = 3;
  o.ppo.sampling = MinibatchSampling::kEpochs;
  o.ppo.gamma = 0.97;
  o.transfer.source_checkpoint = "a/b.ckpt";
  o.transfer.freeze_trunk_updates = 7;
  const TrainerOptions back = TrainerOptionsFromJson(ToJson(o), "test");
  EXPECT_EQ(ToJson(back), ToJson(o));
  EXPECT_EQ(back.network.algo, Algo::kConv);
  EXPECT_EQ(back.network.hidden_sizes, (std::vector<int>{64, 32, 16}));
}

TEST(OptionsTest, UnknownKeysAndBadNamesAreErrors) {
  nlohmann::json j = ToJson(TrainerOptions{});
  j["ppo"]["gama"] = 0.9;
  EXPECT_THAT([&] { TrainerOptionsFromJson(j, "run.json"); },
              ThrowsMessage<InputError>(HasSubstr("ppo.gama")));
  nlohmann::json k = ToJson(TrainerOptions{});
  k["network"]["algo"] = "dqn";
  EXPECT_THAT([&] { TrainerOptionsFromJson(k, "run.json"); },
              ThrowsMessage<InputError>(HasSubstr("rppo, ppo, conv")));
}

TEST(OptionsTest, ValidateNamesTheField) {
  TrainerOptions o;
  o.ppo.minibatch_size = 0;
  EXPECT_THAT([&] { Validate(o); }, ThrowsMessage<InputError>(HasSubstr("ppo.minibatch_size")));
  TrainerOptions p;
  p.ppo.clip_epsilon_final = 0.3;
  EXPECT_THAT([&] { Validate(p); }, ThrowsMessage<InputError>(HasSubstr("ppo.clip_epsilon_final")));
}

}  // namespace
}  // namespace asl::rl

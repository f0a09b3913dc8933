#include "rl/options.h"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_reader.h"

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
  o.ppo.learning_rate_warmup_updates = 100;
  o.ppo.ema_decay = 0.995;
  o.transfer.source_checkpoint = "a/b.ckpt";
  o.transfer.freeze_trunk_updates = 7;
  o.transfer.critic_warmup_updates = 30;
  o.transfer.source_weight = 0.75;
  o.transfer.reset_log_std = true;
  o.transfer.fresh_tensors = {"net.actor.4", "net.critic.4.bias"};
  o.transfer.fresh_only_updates = 12;
  const TrainerOptions back = TrainerOptionsFromJson(ToJson(o), "test");
  EXPECT_EQ(ToJson(back), ToJson(o));
  EXPECT_EQ(back.network.algo, Algo::kConv);
  EXPECT_EQ(back.network.hidden_sizes, (std::vector<int>{64, 32, 16}));
  EXPECT_EQ(back.transfer.fresh_tensors, o.transfer.fresh_tensors);
  EXPECT_EQ(back.ppo.ema_decay, 0.995);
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
  TrainerOptions q;
  q.ppo.learning_rate_warmup_updates = -1;
  EXPECT_THAT([&] { Validate(q); },
              ThrowsMessage<InputError>(HasSubstr("ppo.learning_rate_warmup_updates")));
  for (double weight : {0.0, -0.5, 1.01}) {
    TrainerOptions r;
    r.transfer.source_weight = weight;
    EXPECT_THAT([&] { Validate(r); },
                ThrowsMessage<InputError>(HasSubstr("transfer.source_weight")))
        << weight;
  }
  TrainerOptions s;
  s.transfer.critic_warmup_updates = -1;
  EXPECT_THAT([&] { Validate(s); },
              ThrowsMessage<InputError>(HasSubstr("transfer.critic_warmup_updates")));
  TrainerOptions t;
  t.network.algo = Algo::kD3qn;
  t.transfer.critic_warmup_updates = 10;
  EXPECT_THAT([&] { Validate(t); }, ThrowsMessage<InputError>(HasSubstr("d3qn has no critic")));
  TrainerOptions u;
  u.network.algo = Algo::kD3qn;
  u.transfer.reset_log_std = true;
  EXPECT_THAT([&] { Validate(u); },
              ThrowsMessage<InputError>(HasSubstr("transfer.reset_log_std: d3qn has no log-std")));
  // a fresh tensor is named as the transfer report lists it, "net." first
  for (const std::string name : {"actor.4", "", "net."}) {
    TrainerOptions v;
    v.transfer.fresh_tensors = {"net.actor.4", name};
    EXPECT_THAT([&] { Validate(v); },
                ThrowsMessage<InputError>(HasSubstr("transfer.fresh_tensors[1]: '" + name + "'")))
        << name;
  }
  // the fresh-only first stage needs a fresh tensor, PPO, and no critic warm-up beside it
  TrainerOptions x;
  x.transfer.fresh_only_updates = 5;
  EXPECT_THAT([&] { Validate(x); },
              ThrowsMessage<InputError>(HasSubstr("there is no fresh tensor to train")));
  x.transfer.fresh_tensors = {"net.actor.4"};
  EXPECT_NO_THROW(Validate(x));
  x.transfer.critic_warmup_updates = 10;
  EXPECT_THAT([&] { Validate(x); },
              ThrowsMessage<InputError>(HasSubstr("not together with transfer.critic_warmup")));
  x.transfer.critic_warmup_updates = 0;
  x.network.algo = Algo::kD3qn;
  EXPECT_THAT([&] { Validate(x); },
              ThrowsMessage<InputError>(HasSubstr("transfer.fresh_only_updates: PPO only")));
  TrainerOptions y;
  y.transfer.fresh_only_updates = -1;
  EXPECT_THAT([&] { Validate(y); },
              ThrowsMessage<InputError>(HasSubstr("transfer.fresh_only_updates")));
  // the moving average: a decay in [0, 1), PPO only
  for (double decay : {-0.1, 1.0, 1.5}) {
    TrainerOptions z;
    z.ppo.ema_decay = decay;
    EXPECT_THAT([&] { Validate(z); }, ThrowsMessage<InputError>(HasSubstr("ppo.ema_decay")))
        << decay;
  }
  TrainerOptions averaged;
  averaged.ppo.ema_decay = 0.99;
  EXPECT_NO_THROW(Validate(averaged));
  averaged.network.algo = Algo::kD3qn;
  EXPECT_THAT([&] { Validate(averaged); },
              ThrowsMessage<InputError>(HasSubstr("ppo.ema_decay: PPO only")));
  nlohmann::json w = ToJson(TrainerOptions{});
  w["transfer"]["fresh_tensors"] = "net.actor.4";
  EXPECT_THAT([&] { TrainerOptionsFromJson(w, "run.json"); },
              ThrowsMessage<InputError>(HasSubstr("fresh_tensors")));
}

// Every trainer config shipped with the repository (bench/results/configs, used by
// bench/results/reproduce.sh) parses strictly and passes Validate.
TEST(OptionsTest, EveryShippedConfigLoads) {
  const std::filesystem::path folder =
      std::filesystem::path(ASL_SOURCE_DIR) / "bench" / "results" / "configs";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const std::string source = entry.path().string();
    TrainerOptions options;
    EXPECT_NO_THROW(
        options = TrainerOptionsFromJson(ParseJsonText(ReadFile(entry.path()), source), source));
    EXPECT_NO_THROW(Validate(options));
    ++loaded;
  }
  EXPECT_GE(loaded, 1) << "no trainer configs in " << folder;
}

}  // namespace
}  // namespace asl::rl

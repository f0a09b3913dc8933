#include "rl/options.h"

#include <cmath>
#include <sstream>

#include "common/error.h"
#include "common/json_reader.h"

namespace asl::rl {
namespace {

template <typename Enum>
struct Names {
  Enum value;
  const char* name;
};

constexpr Names<Algo> kAlgoNames[] = {
    {Algo::kRppo, "rppo"}, {Algo::kPpo, "ppo"}, {Algo::kConv, "conv"}, {Algo::kD3qn, "d3qn"}};
constexpr Names<EntityReduction> kReductionNames[] = {{EntityReduction::kFlatten, "flatten"},
                                                      {EntityReduction::kMaxPool, "max_pool"},
                                                      {EntityReduction::kMeanPool, "mean_pool"}};
constexpr Names<MinibatchSampling> kSamplingNames[] = {
    {MinibatchSampling::kWithReplacement, "with_replacement"},
    {MinibatchSampling::kEpochs, "epochs"}};

template <typename Enum, size_t N>
Enum Parse(const Names<Enum> (&names)[N], const std::string& name, const char* what) {
  std::string valid;
  for (const auto& entry : names) {
    if (name == entry.name) return entry.value;
    valid += valid.empty() ? "" : ", ";
    valid += entry.name;
  }
  throw InputError(std::string("unknown ") + what + " '" + name + "' (valid: " + valid + ")");
}

template <typename Enum, size_t N>
std::string Name(const Names<Enum> (&names)[N], Enum value) {
  for (const auto& entry : names) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

void Check(bool condition, const std::string& field, const std::string& rule, double value) {
  if (condition) return;
  std::ostringstream message;
  message << "training options: " << field << ": " << rule << " (got " << value << ")";
  throw InputError(message.str());
}

}  // namespace

Algo ParseAlgo(const std::string& name) { return Parse(kAlgoNames, name, "algo"); }
std::string ToString(Algo algo) { return Name(kAlgoNames, algo); }
EntityReduction ParseEntityReduction(const std::string& name) {
  return Parse(kReductionNames, name, "entity reduction");
}
std::string ToString(EntityReduction reduction) { return Name(kReductionNames, reduction); }
MinibatchSampling ParseMinibatchSampling(const std::string& name) {
  return Parse(kSamplingNames, name, "minibatch sampling");
}
std::string ToString(MinibatchSampling sampling) { return Name(kSamplingNames, sampling); }

void Validate(const TrainerOptions& o) {
  Check(o.total_steps > 0, "total_steps", "must be > 0", static_cast<double>(o.total_steps));
  Check(o.num_envs >= 1 && o.num_envs <= 256, "num_envs", "must be in [1, 256]", o.num_envs);
  Check(o.actor_threads >= 1 && o.actor_threads <= 64, "actor_threads", "must be in [1, 64]",
        o.actor_threads);
  Check(o.learner_threads >= 1 && o.learner_threads <= 64, "learner_threads", "must be in [1, 64]",
        o.learner_threads);
  Check(o.inference_threads >= 1 && o.inference_threads <= 64, "inference_threads",
        "must be in [1, 64]", o.inference_threads);
  Check(o.checkpoint_every_updates >= 1, "checkpoint_every_updates", "must be >= 1",
        o.checkpoint_every_updates);
  Check(o.keep_checkpoint_every_updates >= 0, "keep_checkpoint_every_updates",
        "must be >= 0 (0 keeps none)", o.keep_checkpoint_every_updates);
  const NetworkOptions& n = o.network;
  Check(n.conv1_channels > 0, "network.conv1_channels", "must be > 0", n.conv1_channels);
  Check(n.conv2_channels > 0, "network.conv2_channels", "must be > 0", n.conv2_channels);
  Check(n.conv3_channels > 0, "network.conv3_channels", "must be > 0", n.conv3_channels);
  Check(n.relational_blocks >= 0 && n.relational_blocks <= 8, "network.relational_blocks",
        "must be in [0, 8]", n.relational_blocks);
  Check(n.attention_heads > 0, "network.attention_heads", "must be > 0", n.attention_heads);
  Check(n.key_size > 0, "network.key_size", "must be > 0", n.key_size);
  Check(n.relational_mlp_hidden > 0, "network.relational_mlp_hidden", "must be > 0",
        n.relational_mlp_hidden);
  Check(!n.hidden_sizes.empty(), "network.hidden_sizes",
        "needs at least one layer (e.g. [400, 200])", 0);
  for (int size : n.hidden_sizes) Check(size > 0, "network.hidden_sizes[]", "must be > 0", size);
  Check(std::isfinite(n.initial_log_std) && std::abs(n.initial_log_std) <= 5,
        "network.initial_log_std", "must be in [-5, 5]", n.initial_log_std);
  Check(o.observation.frame_stack >= 1 && o.observation.frame_stack <= 16,
        "observation.frame_stack", "must be in [1, 16]", o.observation.frame_stack);
  const PpoOptions& p = o.ppo;
  Check(p.rollout_length >= 1, "ppo.rollout_length", "must be >= 1", p.rollout_length);
  Check(p.minibatch_size >= 1, "ppo.minibatch_size", "must be >= 1", p.minibatch_size);
  Check(p.num_minibatches >= 1, "ppo.num_minibatches", "must be >= 1", p.num_minibatches);
  Check(p.epochs >= 1, "ppo.epochs", "must be >= 1", p.epochs);
  Check(p.gamma > 0 && p.gamma <= 1, "ppo.gamma", "must be in (0, 1]", p.gamma);
  Check(p.gae_lambda >= 0 && p.gae_lambda <= 1, "ppo.gae_lambda", "must be in [0, 1]",
        p.gae_lambda);
  Check(p.clip_epsilon > 0 && p.clip_epsilon < 1, "ppo.clip_epsilon", "must be in (0, 1)",
        p.clip_epsilon);
  Check(p.clip_epsilon_final > 0 && p.clip_epsilon_final <= p.clip_epsilon,
        "ppo.clip_epsilon_final", "must be in (0, clip_epsilon]", p.clip_epsilon_final);
  Check(p.value_coef >= 0 && std::isfinite(p.value_coef), "ppo.value_coef", "must be >= 0",
        p.value_coef);
  Check(p.entropy_coef >= 0 && std::isfinite(p.entropy_coef), "ppo.entropy_coef", "must be >= 0",
        p.entropy_coef);
  Check(p.action_bound_coef >= 0 && std::isfinite(p.action_bound_coef), "ppo.action_bound_coef",
        "must be >= 0", p.action_bound_coef);
  Check(p.learning_rate > 0 && p.learning_rate < 1, "ppo.learning_rate", "must be in (0, 1)",
        p.learning_rate);
  Check(p.learning_rate_final > 0 && p.learning_rate_final <= p.learning_rate,
        "ppo.learning_rate_final", "must be in (0, learning_rate]", p.learning_rate_final);
  Check(p.learning_rate_warmup_updates >= 0, "ppo.learning_rate_warmup_updates", "must be >= 0",
        p.learning_rate_warmup_updates);
  Check(p.adam_beta1 >= 0 && p.adam_beta1 < 1, "ppo.adam_beta1", "must be in [0, 1)", p.adam_beta1);
  Check(p.adam_beta2 >= 0 && p.adam_beta2 < 1, "ppo.adam_beta2", "must be in [0, 1)", p.adam_beta2);
  Check(p.adam_epsilon > 0, "ppo.adam_epsilon", "must be > 0", p.adam_epsilon);
  Check(std::isfinite(p.max_grad_norm), "ppo.max_grad_norm", "must be finite", p.max_grad_norm);
  Check(p.ema_decay >= 0 && p.ema_decay < 1, "ppo.ema_decay", "must be in [0, 1) (0: off)",
        p.ema_decay);
  if (n.algo == Algo::kD3qn && p.ema_decay > 0) {
    throw InputError(
        "ppo.ema_decay: PPO only (d3qn keeps a target network instead); set it to 0 (asl train: "
        "drop --ema-decay)");
  }
  Check(n.num_actions >= 1 && n.num_actions <= 1024, "network.num_actions", "must be in [1, 1024]",
        n.num_actions);
  const D3qnOptions& d = o.d3qn;
  Check(d.replay_capacity >= 2, "d3qn.replay_capacity", "must be >= 2", d.replay_capacity);
  Check(d.warmup_steps >= 0, "d3qn.warmup_steps", "must be >= 0",
        static_cast<double>(d.warmup_steps));
  Check(d.train_every_steps >= 1, "d3qn.train_every_steps", "must be >= 1", d.train_every_steps);
  Check(d.gradient_steps >= 1, "d3qn.gradient_steps", "must be >= 1", d.gradient_steps);
  Check(d.batch_size >= 1, "d3qn.batch_size", "must be >= 1", d.batch_size);
  Check(d.steps_per_update >= 1, "d3qn.steps_per_update", "must be >= 1", d.steps_per_update);
  Check(d.gamma >= 0 && d.gamma <= 1, "d3qn.gamma", "must be in [0, 1]", d.gamma);
  Check(d.learning_rate > 0 && d.learning_rate < 1, "d3qn.learning_rate", "must be in (0, 1)",
        d.learning_rate);
  Check(d.learning_rate_final > 0 && d.learning_rate_final <= d.learning_rate,
        "d3qn.learning_rate_final", "must be in (0, learning_rate]", d.learning_rate_final);
  Check(d.adam_beta1 >= 0 && d.adam_beta1 < 1, "d3qn.adam_beta1", "must be in [0, 1)",
        d.adam_beta1);
  Check(d.adam_beta2 >= 0 && d.adam_beta2 < 1, "d3qn.adam_beta2", "must be in [0, 1)",
        d.adam_beta2);
  Check(d.adam_epsilon > 0, "d3qn.adam_epsilon", "must be > 0", d.adam_epsilon);
  Check(d.huber_delta > 0 && std::isfinite(d.huber_delta), "d3qn.huber_delta", "must be > 0",
        d.huber_delta);
  Check(std::isfinite(d.max_grad_norm), "d3qn.max_grad_norm", "must be finite", d.max_grad_norm);
  Check(d.target_update_every_steps >= 1, "d3qn.target_update_every_steps", "must be >= 1",
        static_cast<double>(d.target_update_every_steps));
  Check(d.target_tau >= 0 && d.target_tau <= 1, "d3qn.target_tau", "must be in [0, 1]",
        d.target_tau);
  Check(d.epsilon_start >= 0 && d.epsilon_start <= 1, "d3qn.epsilon_start", "must be in [0, 1]",
        d.epsilon_start);
  Check(d.epsilon_final >= 0 && d.epsilon_final <= d.epsilon_start, "d3qn.epsilon_final",
        "must be in [0, epsilon_start]", d.epsilon_final);
  Check(d.epsilon_decay_fraction >= 0 && d.epsilon_decay_fraction <= 1,
        "d3qn.epsilon_decay_fraction", "must be in [0, 1]", d.epsilon_decay_fraction);
  Check(o.transfer.freeze_trunk_updates >= 0, "transfer.freeze_trunk_updates", "must be >= 0",
        o.transfer.freeze_trunk_updates);
  Check(o.transfer.critic_warmup_updates >= 0, "transfer.critic_warmup_updates", "must be >= 0",
        o.transfer.critic_warmup_updates);
  if (n.algo == Algo::kD3qn && o.transfer.critic_warmup_updates > 0) {
    throw InputError(
        "transfer.critic_warmup_updates: d3qn has no critic to warm up; set it to 0 (or use "
        "transfer.freeze_trunk_updates)");
  }
  Check(o.transfer.source_weight > 0 && o.transfer.source_weight <= 1, "transfer.source_weight",
        "must be in (0, 1] (1: copy the source as it is)", o.transfer.source_weight);
  if (n.algo == Algo::kD3qn && o.transfer.reset_log_std) {
    throw InputError(
        "transfer.reset_log_std: d3qn has no log-std (its actions are discrete); set it to "
        "false (asl finetune: drop --reset-log-std)");
  }
  for (size_t i = 0; i < o.transfer.fresh_tensors.size(); ++i) {
    const std::string& name = o.transfer.fresh_tensors[i];
    if (name.rfind("net.", 0) != 0 || name.size() <= 4) {
      throw InputError("transfer.fresh_tensors[" + std::to_string(i) + "]: '" + name +
                       "' is not a network tensor or module; name one as the transfer report "
                       "lists them, e.g. \"net.actor.4\" (the actor's output layer)");
    }
  }
  Check(o.transfer.fresh_only_updates >= 0, "transfer.fresh_only_updates", "must be >= 0",
        o.transfer.fresh_only_updates);
  if (o.transfer.fresh_only_updates > 0) {
    if (n.algo == Algo::kD3qn) {
      throw InputError(
          "transfer.fresh_only_updates: PPO only (d3qn has no critic to train beside the fresh "
          "tensors); set it to 0");
    }
    if (o.transfer.fresh_tensors.empty() && !o.transfer.reset_log_std) {
      throw InputError(
          "transfer.fresh_only_updates: there is no fresh tensor to train; name one in "
          "transfer.fresh_tensors (asl finetune --fresh net.actor.4) or set it to 0");
    }
    if (o.transfer.critic_warmup_updates > 0) {
      throw InputError(
          "transfer.fresh_only_updates: not together with transfer.critic_warmup_updates (the "
          "critic already learns in the fresh-only updates); set one of them to 0");
    }
  }
}

nlohmann::json ToJson(const TrainerOptions& o) {
  const NetworkOptions& n = o.network;
  const PpoOptions& p = o.ppo;
  const D3qnOptions& d = o.d3qn;
  return {
      {"seed", o.seed},
      {"total_steps", o.total_steps},
      {"num_envs", o.num_envs},
      {"actor_threads", o.actor_threads},
      {"learner_threads", o.learner_threads},
      {"inference_threads", o.inference_threads},
      {"checkpoint_every_updates", o.checkpoint_every_updates},
      {"keep_checkpoint_every_updates", o.keep_checkpoint_every_updates},
      {"run_dir", o.run_dir},
      {"resume", o.resume},
      {"network",
       {{"algo", ToString(n.algo)},
        {"conv1_channels", n.conv1_channels},
        {"conv2_channels", n.conv2_channels},
        {"conv3_channels", n.conv3_channels},
        {"relational_blocks", n.relational_blocks},
        {"attention_heads", n.attention_heads},
        {"key_size", n.key_size},
        {"relational_mlp_hidden", n.relational_mlp_hidden},
        {"reduction", ToString(n.reduction)},
        {"hidden_sizes", n.hidden_sizes},
        {"initial_log_std", n.initial_log_std},
        {"num_actions", n.num_actions}}},
      {"observation",
       {{"frame_stack", o.observation.frame_stack}, {"use_state", o.observation.use_state}}},
      {"ppo",
       {{"rollout_length", p.rollout_length},
        {"minibatch_size", p.minibatch_size},
        {"sampling", ToString(p.sampling)},
        {"num_minibatches", p.num_minibatches},
        {"epochs", p.epochs},
        {"gamma", p.gamma},
        {"gae_lambda", p.gae_lambda},
        {"clip_epsilon", p.clip_epsilon},
        {"clip_epsilon_final", p.clip_epsilon_final},
        {"value_coef", p.value_coef},
        {"entropy_coef", p.entropy_coef},
        {"action_bound_coef", p.action_bound_coef},
        {"learning_rate", p.learning_rate},
        {"learning_rate_final", p.learning_rate_final},
        {"learning_rate_warmup_updates", p.learning_rate_warmup_updates},
        {"adam_beta1", p.adam_beta1},
        {"adam_beta2", p.adam_beta2},
        {"adam_epsilon", p.adam_epsilon},
        {"max_grad_norm", p.max_grad_norm},
        {"normalize_advantages", p.normalize_advantages},
        {"ema_decay", p.ema_decay}}},
      {"d3qn",
       {{"replay_capacity", d.replay_capacity},
        {"warmup_steps", d.warmup_steps},
        {"train_every_steps", d.train_every_steps},
        {"gradient_steps", d.gradient_steps},
        {"batch_size", d.batch_size},
        {"steps_per_update", d.steps_per_update},
        {"gamma", d.gamma},
        {"learning_rate", d.learning_rate},
        {"learning_rate_final", d.learning_rate_final},
        {"adam_beta1", d.adam_beta1},
        {"adam_beta2", d.adam_beta2},
        {"adam_epsilon", d.adam_epsilon},
        {"huber_delta", d.huber_delta},
        {"max_grad_norm", d.max_grad_norm},
        {"target_update_every_steps", d.target_update_every_steps},
        {"target_tau", d.target_tau},
        {"epsilon_start", d.epsilon_start},
        {"epsilon_final", d.epsilon_final},
        {"epsilon_decay_fraction", d.epsilon_decay_fraction},
        {"double_q", d.double_q},
        {"dueling", d.dueling}}},
      {"transfer",
       {{"source_checkpoint", o.transfer.source_checkpoint},
        {"freeze_trunk_updates", o.transfer.freeze_trunk_updates},
        {"critic_warmup_updates", o.transfer.critic_warmup_updates},
        {"source_weight", o.transfer.source_weight},
        {"reset_log_std", o.transfer.reset_log_std},
        {"fresh_tensors", o.transfer.fresh_tensors},
        {"fresh_only_updates", o.transfer.fresh_only_updates}}},
  };
}

TrainerOptions TrainerOptionsFromJson(const nlohmann::json& json, const std::string& source) {
  TrainerOptions o;
  JsonObject top(json, source, "");
  // enum values re-thrown with the file and field, so the message says where the bad name is
  auto parse_enum = [&](JsonObject& object, const char* key, auto parse, auto fallback) {
    if (!object.Has(key)) return fallback;
    JsonValue value = object.Get(key);
    try {
      return parse(value.AsString());
    } catch (const InputError& error) {
      value.Fail(error.what());
    }
  };
  o.seed = static_cast<uint64_t>(top.Integer("seed", static_cast<long long>(o.seed)));
  o.total_steps = top.Integer("total_steps", o.total_steps);
  o.num_envs = static_cast<int>(top.Integer("num_envs", o.num_envs));
  o.actor_threads = static_cast<int>(top.Integer("actor_threads", o.actor_threads));
  o.learner_threads = static_cast<int>(top.Integer("learner_threads", o.learner_threads));
  o.inference_threads = static_cast<int>(top.Integer("inference_threads", o.inference_threads));
  o.checkpoint_every_updates =
      static_cast<int>(top.Integer("checkpoint_every_updates", o.checkpoint_every_updates));
  o.keep_checkpoint_every_updates = static_cast<int>(
      top.Integer("keep_checkpoint_every_updates", o.keep_checkpoint_every_updates));
  o.run_dir = top.String("run_dir", o.run_dir);
  o.resume = top.Bool("resume", o.resume);
  if (top.Has("network")) {
    JsonObject n = top.Object("network");
    NetworkOptions& d = o.network;
    d.algo = parse_enum(n, "algo", ParseAlgo, d.algo);
    d.conv1_channels = static_cast<int>(n.Integer("conv1_channels", d.conv1_channels));
    d.conv2_channels = static_cast<int>(n.Integer("conv2_channels", d.conv2_channels));
    d.conv3_channels = static_cast<int>(n.Integer("conv3_channels", d.conv3_channels));
    d.relational_blocks = static_cast<int>(n.Integer("relational_blocks", d.relational_blocks));
    d.attention_heads = static_cast<int>(n.Integer("attention_heads", d.attention_heads));
    d.key_size = static_cast<int>(n.Integer("key_size", d.key_size));
    d.relational_mlp_hidden =
        static_cast<int>(n.Integer("relational_mlp_hidden", d.relational_mlp_hidden));
    d.reduction = parse_enum(n, "reduction", ParseEntityReduction, d.reduction);
    if (n.Has("hidden_sizes")) {
      d.hidden_sizes.clear();
      JsonArray sizes = n.Array("hidden_sizes");
      for (size_t i = 0; i < sizes.size(); ++i) {
        d.hidden_sizes.push_back(static_cast<int>(sizes[i].AsInteger()));
      }
    }
    d.initial_log_std = n.Number("initial_log_std", d.initial_log_std);
    d.num_actions = static_cast<int>(n.Integer("num_actions", d.num_actions));
    n.Finish();
  }
  if (top.Has("observation")) {
    JsonObject b = top.Object("observation");
    o.observation.frame_stack =
        static_cast<int>(b.Integer("frame_stack", o.observation.frame_stack));
    o.observation.use_state = b.Bool("use_state", o.observation.use_state);
    b.Finish();
  }
  if (top.Has("ppo")) {
    JsonObject q = top.Object("ppo");
    PpoOptions& p = o.ppo;
    p.rollout_length = static_cast<int>(q.Integer("rollout_length", p.rollout_length));
    p.minibatch_size = static_cast<int>(q.Integer("minibatch_size", p.minibatch_size));
    p.sampling = parse_enum(q, "sampling", ParseMinibatchSampling, p.sampling);
    p.num_minibatches = static_cast<int>(q.Integer("num_minibatches", p.num_minibatches));
    p.epochs = static_cast<int>(q.Integer("epochs", p.epochs));
    p.gamma = q.Number("gamma", p.gamma);
    p.gae_lambda = q.Number("gae_lambda", p.gae_lambda);
    p.clip_epsilon = q.Number("clip_epsilon", p.clip_epsilon);
    p.clip_epsilon_final = q.Number("clip_epsilon_final", p.clip_epsilon_final);
    p.value_coef = q.Number("value_coef", p.value_coef);
    p.entropy_coef = q.Number("entropy_coef", p.entropy_coef);
    p.action_bound_coef = q.Number("action_bound_coef", p.action_bound_coef);
    p.learning_rate = q.Number("learning_rate", p.learning_rate);
    p.learning_rate_final = q.Number("learning_rate_final", p.learning_rate_final);
    p.learning_rate_warmup_updates =
        static_cast<int>(q.Integer("learning_rate_warmup_updates", p.learning_rate_warmup_updates));
    p.adam_beta1 = q.Number("adam_beta1", p.adam_beta1);
    p.adam_beta2 = q.Number("adam_beta2", p.adam_beta2);
    p.adam_epsilon = q.Number("adam_epsilon", p.adam_epsilon);
    p.max_grad_norm = q.Number("max_grad_norm", p.max_grad_norm);
    p.normalize_advantages = q.Bool("normalize_advantages", p.normalize_advantages);
    p.ema_decay = q.Number("ema_decay", p.ema_decay);
    q.Finish();
  }
  if (top.Has("d3qn")) {
    JsonObject q = top.Object("d3qn");
    D3qnOptions& d = o.d3qn;
    d.replay_capacity = static_cast<int>(q.Integer("replay_capacity", d.replay_capacity));
    d.warmup_steps = q.Integer("warmup_steps", d.warmup_steps);
    d.train_every_steps = static_cast<int>(q.Integer("train_every_steps", d.train_every_steps));
    d.gradient_steps = static_cast<int>(q.Integer("gradient_steps", d.gradient_steps));
    d.batch_size = static_cast<int>(q.Integer("batch_size", d.batch_size));
    d.steps_per_update = static_cast<int>(q.Integer("steps_per_update", d.steps_per_update));
    d.gamma = q.Number("gamma", d.gamma);
    d.learning_rate = q.Number("learning_rate", d.learning_rate);
    d.learning_rate_final = q.Number("learning_rate_final", d.learning_rate_final);
    d.adam_beta1 = q.Number("adam_beta1", d.adam_beta1);
    d.adam_beta2 = q.Number("adam_beta2", d.adam_beta2);
    d.adam_epsilon = q.Number("adam_epsilon", d.adam_epsilon);
    d.huber_delta = q.Number("huber_delta", d.huber_delta);
    d.max_grad_norm = q.Number("max_grad_norm", d.max_grad_norm);
    d.target_update_every_steps =
        q.Integer("target_update_every_steps", d.target_update_every_steps);
    d.target_tau = q.Number("target_tau", d.target_tau);
    d.epsilon_start = q.Number("epsilon_start", d.epsilon_start);
    d.epsilon_final = q.Number("epsilon_final", d.epsilon_final);
    d.epsilon_decay_fraction = q.Number("epsilon_decay_fraction", d.epsilon_decay_fraction);
    d.double_q = q.Bool("double_q", d.double_q);
    d.dueling = q.Bool("dueling", d.dueling);
    q.Finish();
  }
  if (top.Has("transfer")) {
    JsonObject t = top.Object("transfer");
    o.transfer.source_checkpoint = t.String("source_checkpoint", o.transfer.source_checkpoint);
    o.transfer.freeze_trunk_updates =
        static_cast<int>(t.Integer("freeze_trunk_updates", o.transfer.freeze_trunk_updates));
    o.transfer.critic_warmup_updates =
        static_cast<int>(t.Integer("critic_warmup_updates", o.transfer.critic_warmup_updates));
    o.transfer.source_weight = t.Number("source_weight", o.transfer.source_weight);
    o.transfer.reset_log_std = t.Bool("reset_log_std", o.transfer.reset_log_std);
    if (t.Has("fresh_tensors")) {
      o.transfer.fresh_tensors.clear();
      JsonArray names = t.Array("fresh_tensors");
      for (size_t i = 0; i < names.size(); ++i) {
        o.transfer.fresh_tensors.push_back(names[i].AsString());
      }
    }
    o.transfer.fresh_only_updates =
        static_cast<int>(t.Integer("fresh_only_updates", o.transfer.fresh_only_updates));
    t.Finish();
  }
  top.Finish();
  return o;
}

}  // namespace asl::rl

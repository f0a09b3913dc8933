#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

/// @file
/// Every tunable of training, as aggregates with in-class defaults (the defaults are the
/// project's "default config"). Validated once by `Validate()` (the Trainer calls it), and
/// stored in checkpoints as JSON (`ToJson` / `TrainerOptionsFromJson`, strict: unknown keys are
/// errors).

namespace asl::rl {

/// Which network. Names as on the command line: "rppo", "ppo", "conv", "d3qn".
enum class Algo {
  kRppo,  ///< conv trunk with a depthwise-separable 3×3 conv, relational block(s), actor/critic
  kPpo,   ///< the same without the relational block (conv features flattened)
  kConv,  ///< RPPO with a conventional 3×3 64→64 conv instead of the separable one
  /// the D3QN baseline: the `ppo` trunk (flattened) feeding a dueling Q head over the Env's
  /// discrete actions, trained by D3qnTrainer (dueling double DQN, replay, target network)
  kD3qn,
};

/// How the entities leaving the relational block become one feature vector.
enum class EntityReduction {
  kFlatten,   ///< concatenate all entities (keeps *where* each one is; the default)
  kMaxPool,   ///< element-wise max over entities (position only through the (x, y) features)
  kMeanPool,  ///< element-wise mean over entities
};

/// "rppo" / "ppo" / "conv" / "d3qn". @throws InputError listing the valid names.
Algo ParseAlgo(const std::string& name);
std::string ToString(Algo algo);
/// "flatten" / "max_pool" / "mean_pool". @throws InputError listing the valid names.
EntityReduction ParseEntityReduction(const std::string& name);
std::string ToString(EntityReduction reduction);

/// The actor-critic network. Parameter and FLOP counts per layer: `DescribeNetwork`.
struct NetworkOptions {
  Algo algo = Algo::kRppo;
  int conv1_channels = 32;          ///< 8×8 stride-4 conv
  int conv2_channels = 64;          ///< 4×4 stride-2 conv
  int conv3_channels = 64;          ///< the 3×3 (separable or conventional) conv, padding 1
  int relational_blocks = 1;        ///< stacked relational blocks (rppo, conv); usually 1-2
  int attention_heads = 2;          ///< heads of the multi-head dot-product attention
  int key_size = 32;                ///< per-head size of Q, K and V
  int relational_mlp_hidden = 128;  ///< hidden width of the block's two-layer ReLU MLP
  EntityReduction reduction = EntityReduction::kFlatten;
  std::vector<int> hidden_sizes = {400, 200};  ///< actor and critic MLPs (separate), ReLU
  double initial_log_std = -0.5;  ///< state-independent log standard deviation of the Gaussian
  /// d3qn: outputs of the Q head, one per discrete action; must equal the Env's
  /// `num_discrete_actions()` (15: the exploration env's default 3 v × 5 ω grid)
  int num_actions = 15;
};

/// What the network sees, on top of what the Env writes.
struct ObservationOptions {
  int frame_stack = 1;    ///< the last k frames concatenated along channels; 1: no stacking
  bool use_state = true;  ///< feed the Env's state vector (if any) to the actor and critic
};

/// How a rollout of K = num_envs·rollout_length samples is turned into minibatches.
enum class MinibatchSampling {
  kWithReplacement,  ///< the paper's "data batch processing": shuffle, draw minibatches with
                     ///< repetition (num_minibatches of minibatch_size, indices drawn i.i.d.)
  kEpochs,           ///< the standard PPO way: `epochs` passes over a fresh permutation
};
MinibatchSampling ParseMinibatchSampling(const std::string& name);  ///< "with_replacement"/"epochs"
std::string ToString(MinibatchSampling sampling);

/// PPO (the paper's Algorithm 1).
struct PpoOptions {
  int rollout_length = 128;  ///< steps per env per update (K = num_envs·rollout_length)
  int minibatch_size = 256;  ///< samples per gradient step
  MinibatchSampling sampling = MinibatchSampling::kWithReplacement;
  /// Gradient steps per update (with_replacement). 4 × 256 = K: each sample is used once on
  /// average, which keeps the learner's share of the 2 cores near half at ≈47 MFLOP per sample
  /// (fwd + bwd of rppo); 8 doubles the reuse at about 2/3 of the throughput.
  int num_minibatches = 4;
  int epochs = 2;                   ///< passes over the rollout per update (epochs)
  double gamma = 0.99;              ///< discount
  double gae_lambda = 0.95;         ///< GAE λ
  double clip_epsilon = 0.2;        ///< ε of the clipped surrogate at the start of training
  double clip_epsilon_final = 0.1;  ///< ε at the end (linear decay over total_steps)
  double value_coef = 0.5;          ///< c₁, weight of the squared-error value loss
  double entropy_coef = 0.005;      ///< c₂, weight of the entropy bonus
  /// Weight of a penalty on Gaussian means outside the range the env clips actions to:
  /// batch mean of Σ_d max(|μ_d| − 1, 0)². 0 (the paper's Algorithm 1): off. A mean that has
  /// drifted past ±1 makes every sample act the same, so PPO gets no signal on that action any
  /// more (a policy trained in simple.json drives at full speed whatever it sees; fine-tuned in
  /// complex.json it could not learn to slow down). The penalty is 0 inside the range.
  double action_bound_coef = 0.0;
  double learning_rate = 3e-4;        ///< Adam step size at the start
  double learning_rate_final = 1e-4;  ///< at the end (linear decay over total_steps)
  /// The step size rises linearly from learning_rate/N to the schedule's over the first N
  /// updates of a run (0: off, the paper's Algorithm 1). For fine-tuning: Adam starts from a
  /// reset state, and its first steps move every weight by the full step size whatever its
  /// gradient, which rewrites a trained network (approx. KL 2.6 and 10.9 in the first updates
  /// of a simple.json policy fine-tuned in complex.json, against 0.004 from scratch). After a
  /// critic warm-up (TransferOptions::critic_warmup_updates) the rise starts again.
  int learning_rate_warmup_updates = 0;
  double adam_beta1 = 0.9;
  double adam_beta2 = 0.999;
  double adam_epsilon = 1e-5;
  double max_grad_norm = 0.5;        ///< global gradient-norm clip; <= 0: no clipping
  bool normalize_advantages = true;  ///< zero mean, unit std over the whole rollout
  /// Decay d of an exponential moving average of the network's weights, kept beside the trained
  /// ones: after every update θ̄ ← d·θ̄ + (1 − d)·θ, starting from the weights the run starts
  /// with. Checkpoints store it as "ema.net.*"; `asl eval --ema` and `asl export-policy --ema`
  /// act with it. Training never reads it, so a run's trajectory is the same with or without
  /// it. PPO's policy moves a little with every update and its evaluation swings from one
  /// checkpoint to the next; the average is a policy from the recent updates taken together.
  /// 0.99 averages over about the last 100 updates (0.1M steps of 8 × 128). In [0, 1); 0: off.
  double ema_decay = 0.0;
};

/// The D3QN baseline (dueling double DQN, rl/d3qn_trainer.h). The defaults are sized for a
/// budget of about 1 M env steps on 8 envs: ε falls from 1 to 0.05 over the first 20% of
/// training, the replay keeps the last 100 k transitions (≈1.9 GB of 80×60 RGB-D bytes), and one
/// gradient step of 64 samples per 32 env steps replays each transition twice. A gradient step
/// costs 5 forward passes of 64 samples (≈4 GFLOP for 80×60 RGB-D): at DQN's usual replay ratio
/// of 8 the learner alone would hold the run near 100 env steps/s on the 2 cores.
struct D3qnOptions {
  int replay_capacity = 100'000;      ///< transitions kept (summed over envs), oldest dropped first
  int64_t warmup_steps = 10'000;      ///< env steps collected before the first gradient step
  int train_every_steps = 32;         ///< env steps (summed over envs) between learning phases
  int gradient_steps = 1;             ///< gradient steps per learning phase
  int batch_size = 64;                ///< transitions per gradient step, drawn uniformly
  int steps_per_update = 1024;        ///< env steps per update record (CSV row, callback)
  double gamma = 0.99;                ///< discount
  double learning_rate = 2.5e-4;      ///< Adam step size at the start
  double learning_rate_final = 1e-4;  ///< at the end (linear decay over total_steps)
  double adam_beta1 = 0.9;
  double adam_beta2 = 0.999;
  double adam_epsilon = 1e-5;
  double huber_delta = 1.0;     ///< Huber (smooth L1) loss: quadratic within ±δ of the target
  double max_grad_norm = 10.0;  ///< global gradient-norm clip; <= 0: no clipping
  /// env steps between hard target-network copies (8000 = 250 gradient steps by default);
  /// used when target_tau is 0
  int64_t target_update_every_steps = 8'000;
  double target_tau = 0.0;  ///< > 0: Polyak averaging θ' ← τθ + (1−τ)θ' after every gradient step
  double epsilon_start = 1.0;           ///< ε of ε-greedy exploration at step 0
  double epsilon_final = 0.05;          ///< ε after the decay (and of `--stochastic` evaluation)
  double epsilon_decay_fraction = 0.2;  ///< ε decays linearly over this fraction of total_steps
  bool double_q = true;  ///< double-DQN target (argmax by the online net); false: max of target
  bool dueling = true;   ///< V(s) + A(s,a) − mean A; false: one plain Q stream (the A stream)
};

/// Fine-tuning from another run's checkpoint (transfer learning).
struct TransferOptions {
  std::string source_checkpoint;  ///< empty: train from scratch
  int freeze_trunk_updates = 0;   ///< keep the convolutional trunk fixed for the first M updates
  /// For the first M updates train only the critic's MLP, on the value loss: the trunk, the
  /// relational blocks, the actor and its log-std stay as copied. The source's critic predicts
  /// the source world's returns; fitted to the new world first, it gives the first policy
  /// updates advantages of that world. The steps of these updates count towards the run's
  /// budget. PPO only (D3QN has no critic of its own).
  int critic_warmup_updates = 0;
  /// Each copied tensor becomes source_weight * source + (1 - source_weight) * the target's own
  /// fresh initialisation ("shrink and perturb", Ash & Adams 2020: a network warm-started from
  /// other data learns less well than a fresh one, and pulling its weights part of the way back
  /// towards an initialisation restores that). The policy's log-std is copied unchanged. In
  /// (0, 1]; 1: a plain copy.
  double source_weight = 1.0;
  /// Start the policy's log-std at network.initial_log_std instead of copying the source's. A
  /// source trained for long has narrowed its action noise (log-std -0.94 after 2M steps on
  /// simple.json, from -0.5): copied, the fine-tuning explores the new world with that narrow
  /// noise. PPO only (D3QN has no log-std).
  bool reset_log_std = false;
  /// Tensors that keep the target's fresh initialisation instead of being copied: each entry is
  /// a tensor's name or its module's, as the transfer report lists them ("net.actor.4" is the
  /// actor's output layer, its weight and bias; "net.actor" the whole actor MLP). With the
  /// actor's output layer fresh, the fine-tuning starts on the source's features driving as a
  /// fresh policy does (straight ahead at 0.3 m/s), not as the source drove its own world: the
  /// new head of LP-FT (Kumar et al. 2022), tuned together with the rest from the first update
  /// unless fresh_only_updates trains it alone first. An entry that names no tensor of the
  /// network is an error.
  std::vector<std::string> fresh_tensors;
  /// For the first M updates train only the tensors kept fresh (fresh_tensors, and the log-std
  /// with reset_log_std) and the critic's MLP: the trunk, the relational blocks and every copied
  /// actor layer stay as copied, so the new head is fitted to the source's features before they
  /// are tuned (LP-FT's first stage, Kumar et al. 2022: tuning everything under a fresh head
  /// distorts the features while the head is still wrong). The learning-rate warm-up starts
  /// again when the whole network starts learning. The steps of these updates count towards the
  /// run's budget. PPO only; needs a fresh tensor to train; not with critic_warmup_updates.
  int fresh_only_updates = 0;
};

/// Everything a training run needs besides the environments.
struct TrainerOptions {
  uint64_t seed = 1;              ///< one seed reproduces the run (with 1 thread per role)
  int64_t total_steps = 500'000;  ///< environment steps (summed over envs) to train for
  int num_envs = 8;               ///< environments stepped together, one simulator each
  int actor_threads = 2;          ///< threads stepping the envs (the calling thread is one of them)
  int learner_threads = 2;        ///< torch threads during updates (actors are idle then)
  /// torch threads for the batched inference while collecting (the env workers wait then);
  /// 1 is safe, 2 can help on an otherwise idle machine
  int inference_threads = 1;
  int checkpoint_every_updates =
      10;  ///< write run_dir/checkpoint.ckpt every N updates (and on stop)
  /// Also keep the checkpoint of every N-th update as run_dir/checkpoint_u<update>.ckpt (for
  /// evaluating a run along the way, e.g. how many steps it needs to reach a level); 0: keep
  /// none. Kept files are never overwritten by later updates.
  int keep_checkpoint_every_updates = 0;
  std::string run_dir;  ///< folder for checkpoint and CSVs; empty: write nothing
  bool resume = false;  ///< continue from run_dir/checkpoint.ckpt when it exists
  NetworkOptions network;
  ObservationOptions observation;
  PpoOptions ppo;
  D3qnOptions d3qn;  ///< used when network.algo is d3qn
  TransferOptions transfer;
};

/// @throws InputError naming the first invalid field (e.g. "ppo.minibatch_size: must be > 0").
void Validate(const TrainerOptions& options);

nlohmann::json ToJson(const TrainerOptions& options);
/// Strict inverse of ToJson: missing keys keep their defaults, unknown keys are errors.
/// @throws InputError "<source>: <path>: ..." for a bad value or an unknown key.
TrainerOptions TrainerOptionsFromJson(const nlohmann::json& json, const std::string& source);

}  // namespace asl::rl

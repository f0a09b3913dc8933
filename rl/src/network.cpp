#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "common/assert.h"
#include "common/error.h"

#include "network_modules.h"

namespace asl::rl {
namespace internal {
namespace {

int64_t Count(const torch::nn::Module& module, bool weights_only) {
  int64_t count = 0;
  for (const auto& item : module.named_parameters(/*recurse=*/true)) {
    if (weights_only && item.key().find("weight") == std::string::npos) continue;
    if (weights_only && module.name().find("LayerNorm") != std::string::npos) continue;
    count += item.value().numel();
  }
  return count;
}

int ConvOut(int size, int kernel, int stride, int padding) {
  return (size + 2 * padding - kernel) / stride + 1;
}

std::string Shape(std::initializer_list<int64_t> dims) {
  std::string text;
  for (int64_t d : dims) {
    if (!text.empty()) text += "x";
    text += std::to_string(d);
  }
  return text;
}

// An MLP of Linear layers with ReLUs between them, `hidden_sizes` wide, ending in `outputs`.
torch::nn::Sequential MakeMlp(int inputs, const std::vector<int>& hidden_sizes, int outputs) {
  torch::nn::Sequential head;
  int width = inputs;
  for (int hidden : hidden_sizes) {
    head->push_back(torch::nn::Linear(width, hidden));
    head->push_back(torch::nn::ReLU());
    width = hidden;
  }
  head->push_back(torch::nn::Linear(width, outputs));
  return head;
}

// Orthogonal weights (gain √2, the last layer `output_gain`), zero biases.
void InitializeMlp(torch::nn::Sequential& head, double output_gain, std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  const size_t count = head->size();
  for (size_t i = 0; i < count; ++i) {
    auto* linear = head[i]->as<torch::nn::Linear>();
    if (linear == nullptr) continue;
    OrthogonalInit(linear->weight, i + 1 == count ? output_gain : std::sqrt(2.0), rng);
    linear->bias.zero_();
  }
}

// One row per Linear layer of `head`, named "<prefix>.<index>".
void DescribeMlp(NetworkSummary& summary, const std::string& prefix,
                 torch::nn::Sequential head) {  // a handle: the copy shares the modules
  for (size_t i = 0; i < head->size(); ++i) {
    const auto* linear = head[i]->as<torch::nn::Linear>();
    if (linear == nullptr) continue;
    const int64_t in = linear->options.in_features(), out = linear->options.out_features();
    AddLayerRow(summary, prefix + "." + std::to_string(i), Shape({out}), linear, 2 * in * out);
  }
}

}  // namespace

void OrthogonalInit(torch::Tensor weight, double gain, std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  const int64_t rows = weight.size(0);
  const int64_t cols = weight.numel() / rows;
  // a Gaussian matrix from our generator, made orthogonal by QR with sign correction
  std::normal_distribution<double> normal(0.0, 1.0);
  auto flat = torch::empty({rows, cols}, torch::kDouble);
  double* data = flat.data_ptr<double>();
  for (int64_t i = 0; i < rows * cols; ++i) data[i] = normal(rng);
  const bool wide = rows < cols;
  if (wide) flat = flat.t().contiguous();
  auto [q, r] = torch::linalg_qr(flat);
  q = q * torch::sign(torch::diagonal(r)).unsqueeze(0);
  if (wide) q = q.t();
  weight.copy_((q * gain).reshape(weight.sizes()).to(weight.dtype()));
}

RelationalBlockImpl::RelationalBlockImpl(int entity_size, int heads_in, int key_size_in,
                                         int mlp_hidden)
    : heads(heads_in), key_size(key_size_in) {
  const int projected = heads * key_size;
  query = register_module(
      "query", torch::nn::Linear(torch::nn::LinearOptions(entity_size, projected).bias(false)));
  key = register_module(
      "key", torch::nn::Linear(torch::nn::LinearOptions(entity_size, projected).bias(false)));
  value = register_module(
      "value", torch::nn::Linear(torch::nn::LinearOptions(entity_size, projected).bias(false)));
  mlp1 = register_module("mlp1", torch::nn::Linear(projected, mlp_hidden));
  mlp2 = register_module("mlp2", torch::nn::Linear(mlp_hidden, entity_size));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({entity_size})));
}

torch::Tensor RelationalBlockImpl::forward(const torch::Tensor& x) {
  const int64_t batch = x.size(0);
  const int64_t entities = x.size(1);
  // (B, N, h·d) -> (B, h, N, d)
  auto split = [&](const torch::Tensor& t) {
    return t.view({batch, entities, heads, key_size}).transpose(1, 2);
  };
  const torch::Tensor q = split(query(x));
  const torch::Tensor k = split(key(x));
  const torch::Tensor v = split(value(x));
  // eq. (3): softmax(QKᵀ/√d)·V, per head
  const torch::Tensor weights =
      torch::softmax(torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(double(key_size)), -1);
  const torch::Tensor attended =
      torch::matmul(weights, v).transpose(1, 2).reshape({batch, entities, heads * key_size});
  const torch::Tensor update = mlp2(torch::relu(mlp1(attended)));
  return norm(x + update);
}

void RelationalBlockImpl::Initialize(std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  OrthogonalInit(query->weight, 1.0, rng);
  OrthogonalInit(key->weight, 1.0, rng);
  OrthogonalInit(value->weight, 1.0, rng);
  OrthogonalInit(mlp1->weight, std::sqrt(2.0), rng);
  OrthogonalInit(mlp2->weight, 1.0, rng);
  mlp1->bias.zero_();
  mlp2->bias.zero_();
}

void ConvTrunk::RegisterTrunk(torch::nn::Module& owner, const NetworkOptions& options,
                              const NetworkInput& input) {
  using torch::nn::Conv2dOptions;
  conv1_h = ConvOut(input.height, 8, 4, 0);
  conv1_w = ConvOut(input.width, 8, 4, 0);
  conv2_h = ConvOut(conv1_h, 4, 2, 0);
  conv2_w = ConvOut(conv1_w, 4, 2, 0);
  if (conv1_h < 4 || conv1_w < 4 || conv2_h < 1 || conv2_w < 1) {
    throw InputError("network: a " + std::to_string(input.width) + "x" +
                     std::to_string(input.height) +
                     " image is too small for the 8x8/4 and 4x4/2 convolutions (use at least "
                     "28x28 pixels)");
  }
  const int c1 = options.conv1_channels, c2 = options.conv2_channels, c3 = options.conv3_channels;
  conv1 = owner.register_module("conv1",
                                torch::nn::Conv2d(Conv2dOptions(input.channels, c1, 8).stride(4)));
  conv2 = owner.register_module("conv2", torch::nn::Conv2d(Conv2dOptions(c1, c2, 4).stride(2)));
  if (options.algo == Algo::kConv) {
    conv3 = owner.register_module("conv3", torch::nn::Conv2d(Conv2dOptions(c2, c3, 3).padding(1)));
  } else {
    conv3_depthwise = owner.register_module(
        "conv3_depthwise", torch::nn::Conv2d(Conv2dOptions(c2, c2, 3).padding(1).groups(c2)));
    conv3_pointwise =
        owner.register_module("conv3_pointwise", torch::nn::Conv2d(Conv2dOptions(c2, c3, 1)));
  }
}

torch::Tensor ConvTrunk::TrunkForward(const torch::Tensor& images) {
  torch::Tensor x = torch::relu(conv1->forward(images));
  x = torch::relu(conv2->forward(x));
  if (conv3) return torch::relu(conv3->forward(x));
  x = torch::relu(conv3_depthwise->forward(x));
  return torch::relu(conv3_pointwise->forward(x));
}

void ConvTrunk::InitializeTrunk(std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  auto init_conv = [&](const torch::nn::Conv2d& conv) {
    if (!conv) return;
    OrthogonalInit(conv->weight, std::sqrt(2.0), rng);
    conv->bias.zero_();
  };
  init_conv(conv1);
  init_conv(conv2);
  init_conv(conv3);
  init_conv(conv3_depthwise);
  init_conv(conv3_pointwise);
}

void ConvTrunk::DescribeTrunk(const NetworkOptions& options, const NetworkInput& input,
                              NetworkSummary& summary) const {
  const int64_t entities = static_cast<int64_t>(conv2_h) * conv2_w;
  const int c1 = options.conv1_channels, c2 = options.conv2_channels, c3 = options.conv3_channels;
  AddLayerRow(summary, "conv1", Shape({c1, conv1_h, conv1_w}), conv1.get(),
              2LL * c1 * conv1_h * conv1_w * input.channels * 64);
  AddLayerRow(summary, "conv2", Shape({c2, conv2_h, conv2_w}), conv2.get(),
              2LL * c2 * entities * c1 * 16);
  if (conv3) {
    AddLayerRow(summary, "conv3", Shape({c3, conv2_h, conv2_w}), conv3.get(),
                2LL * c3 * entities * c2 * 9);
  } else {
    AddLayerRow(summary, "conv3_depthwise", Shape({c2, conv2_h, conv2_w}), conv3_depthwise.get(),
                2LL * c2 * entities * 9);
    AddLayerRow(summary, "conv3_pointwise", Shape({c3, conv2_h, conv2_w}), conv3_pointwise.get(),
                2LL * c3 * entities * c2);
  }
}

void AddLayerRow(NetworkSummary& summary, std::string name, std::string output,
                 const torch::nn::Module* module, int64_t flops) {
  LayerInfo row;
  row.name = std::move(name);
  row.output = std::move(output);
  if (module != nullptr) {
    row.weights = Count(*module, true);
    row.parameters = Count(*module, false);
  }
  row.flops = flops;
  summary.layers.push_back(row);
}

void TotalLayerRows(NetworkSummary& summary) {
  summary.parameters = 0;
  summary.flops = 0;
  for (const LayerInfo& row : summary.layers) {
    summary.parameters += row.parameters;
    summary.flops += row.flops;
  }
}

ActorCriticImpl::ActorCriticImpl(const NetworkOptions& options_in, const NetworkInput& input_in)
    : options(options_in), input(input_in) {
  if (options.algo == Algo::kD3qn) {
    throw InputError(
        "network: d3qn is a Q network over discrete actions, not an actor-critic (train it with "
        "rl::MakeTrainingRun or rl::D3qnTrainer)");
  }
  RegisterTrunk(*this, options, input);
  const int c3 = options.conv3_channels;
  const int entities = conv2_h * conv2_w;
  const bool use_relational = options.algo != Algo::kPpo && options.relational_blocks > 0;
  entity_size = use_relational ? c3 + 2 : c3;
  relational = register_module("relational", torch::nn::ModuleList());
  if (use_relational) {
    for (int i = 0; i < options.relational_blocks; ++i) {
      relational->push_back(RelationalBlock(entity_size, options.attention_heads, options.key_size,
                                            options.relational_mlp_hidden));
    }
  }
  const bool pooled = use_relational && options.reduction != EntityReduction::kFlatten;
  feature_size = (pooled ? entity_size : entities * entity_size) + input.state_size;

  // entity coordinates: x across the columns, y down the rows, both in [-1, 1]
  coordinates = torch::zeros({entities, 2});
  for (int y = 0; y < conv2_h; ++y) {
    for (int x = 0; x < conv2_w; ++x) {
      coordinates[y * conv2_w + x][0] = conv2_w > 1 ? -1.0 + 2.0 * x / (conv2_w - 1) : 0.0;
      coordinates[y * conv2_w + x][1] = conv2_h > 1 ? -1.0 + 2.0 * y / (conv2_h - 1) : 0.0;
    }
  }
  coordinates = register_buffer("coordinates", coordinates);

  actor = register_module("actor", MakeMlp(feature_size, options.hidden_sizes, 2));
  critic = register_module("critic", MakeMlp(feature_size, options.hidden_sizes, 1));
  log_std = register_parameter("log_std", torch::full({2}, options.initial_log_std));
}

ActorCriticImpl::Output ActorCriticImpl::forward(const torch::Tensor& images,
                                                 const torch::Tensor& states) {
  const torch::Tensor x = TrunkForward(images);
  const int64_t batch = x.size(0);
  torch::Tensor features;
  if (relational->size() > 0) {
    // entities: (B, C, H, W) -> (B, H·W, C) with (x, y) appended
    torch::Tensor entities = x.flatten(2).transpose(1, 2);
    entities = torch::cat({entities, coordinates.unsqueeze(0).expand({batch, -1, -1})}, 2);
    for (const auto& block : *relational) {
      entities = block->as<RelationalBlock>()->forward(entities);
    }
    switch (options.reduction) {
      case EntityReduction::kFlatten:
        features = entities.flatten(1);
        break;
      case EntityReduction::kMaxPool:
        features = std::get<0>(entities.max(1));
        break;
      case EntityReduction::kMeanPool:
        features = entities.mean(1);
        break;
    }
  } else {
    features = x.flatten(1);
  }
  if (input.state_size > 0) features = torch::cat({features, states}, 1);
  return {actor->forward(features), critic->forward(features).squeeze(1)};
}

void ActorCriticImpl::Initialize(std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  InitializeTrunk(rng);
  for (const auto& block : *relational) block->as<RelationalBlock>()->Initialize(rng);
  InitializeMlp(actor, 0.01, rng);
  InitializeMlp(critic, 1.0, rng);
  log_std.fill_(options.initial_log_std);
}

std::vector<torch::Tensor> ActorCriticImpl::TrunkParameters() const {
  std::vector<torch::Tensor> trunk;
  for (const auto& item : named_parameters()) {
    if (item.key().rfind("conv", 0) == 0) trunk.push_back(item.value());
  }
  return trunk;
}

NetworkSummary ActorCriticImpl::Describe() const {
  NetworkSummary summary;
  const int64_t entities = static_cast<int64_t>(conv2_h) * conv2_w;
  auto add = [&](std::string name, std::string output, const torch::nn::Module* module,
                 int64_t flops) {
    AddLayerRow(summary, std::move(name), std::move(output), module, flops);
  };
  DescribeTrunk(options, input, summary);
  torch::nn::ModuleList blocks = relational;  // a non-const handle to the same modules
  for (size_t b = 0; b < blocks->size(); ++b) {
    const auto* block = blocks[b]->as<RelationalBlock>();
    const std::string prefix = "relational." + std::to_string(b) + ".";
    const int64_t projected = static_cast<int64_t>(block->heads) * block->key_size;
    const int64_t hidden = options.relational_mlp_hidden;
    const std::string entity_shape = Shape({entities, entity_size});
    add(prefix + "query", Shape({entities, projected}), block->query.get(),
        2 * entities * entity_size * projected);
    add(prefix + "key", Shape({entities, projected}), block->key.get(),
        2 * entities * entity_size * projected);
    add(prefix + "value", Shape({entities, projected}), block->value.get(),
        2 * entities * entity_size * projected);
    add(prefix + "attention", Shape({entities, projected}), nullptr,
        2 * 2 * block->heads * entities * entities * block->key_size);
    add(prefix + "mlp1", Shape({entities, hidden}), block->mlp1.get(),
        2 * entities * projected * hidden);
    add(prefix + "mlp2", entity_shape, block->mlp2.get(), 2 * entities * hidden * entity_size);
    add(prefix + "norm", entity_shape, block->norm.get(), 0);
  }
  DescribeMlp(summary, "actor", actor);
  DescribeMlp(summary, "critic", critic);
  add("log_std", "2", nullptr, 0);
  summary.layers.back().parameters = log_std.numel();
  TotalLayerRows(summary);
  summary.entities = static_cast<int>(entities);
  summary.feature_size = feature_size;
  return summary;
}

torch::Tensor CombineDueling(const torch::Tensor& value, const torch::Tensor& advantages) {
  const torch::Tensor v = value.dim() == 1 ? value.unsqueeze(1) : value;
  return v + advantages - advantages.mean(1, /*keepdim=*/true);
}

torch::Tensor DqnTargets(const torch::Tensor& rewards, const torch::Tensor& terminal,
                         const torch::Tensor& next_q_online, const torch::Tensor& next_q_target,
                         double gamma, bool double_q) {
  torch::NoGradGuard no_grad;
  torch::Tensor next_value;
  if (double_q) {
    // the online net picks the action, the target net values it (van Hasselt et al. 2016)
    const torch::Tensor best = next_q_online.argmax(1, /*keepdim=*/true);
    next_value = next_q_target.gather(1, best).squeeze(1);
  } else {
    next_value = std::get<0>(next_q_target.max(1));
  }
  return rewards + gamma * (1.0 - terminal) * next_value;
}

torch::Tensor HuberLoss(const torch::Tensor& error, double delta) {
  const torch::Tensor magnitude = error.abs();
  const torch::Tensor quadratic = torch::clamp_max(magnitude, delta);
  const torch::Tensor linear = magnitude - quadratic;
  return (0.5 * quadratic * quadratic + delta * linear).mean();
}

DuelingQImpl::DuelingQImpl(const NetworkOptions& options_in, const NetworkInput& input_in,
                           bool dueling_in)
    : options(options_in), input(input_in), dueling(dueling_in) {
  if (options.algo != Algo::kD3qn) {
    throw InputError("network: the dueling Q network is the d3qn network (algo is '" +
                     ToString(options.algo) + "')");
  }
  RegisterTrunk(*this, options, input);
  feature_size = conv2_h * conv2_w * options.conv3_channels + input.state_size;
  if (dueling) value = register_module("value", MakeMlp(feature_size, options.hidden_sizes, 1));
  advantage = register_module("advantage",
                              MakeMlp(feature_size, options.hidden_sizes, options.num_actions));
}

torch::Tensor DuelingQImpl::forward(const torch::Tensor& images, const torch::Tensor& states) {
  torch::Tensor features = TrunkForward(images).flatten(1);
  if (input.state_size > 0) features = torch::cat({features, states}, 1);
  const torch::Tensor advantages = advantage->forward(features);
  if (!dueling) return advantages;
  return CombineDueling(value->forward(features), advantages);
}

void DuelingQImpl::Initialize(std::mt19937_64& rng) {
  InitializeTrunk(rng);
  if (dueling) InitializeMlp(value, 1.0, rng);
  InitializeMlp(advantage, 0.01, rng);
}

NetworkSummary DuelingQImpl::Describe() const {
  NetworkSummary summary;
  DescribeTrunk(options, input, summary);
  if (dueling) DescribeMlp(summary, "value", value);
  DescribeMlp(summary, "advantage", advantage);
  TotalLayerRows(summary);
  summary.entities = conv2_h * conv2_w;
  summary.feature_size = feature_size;
  return summary;
}

void AdamState::Reset(const std::vector<torch::Tensor>& params) {
  m.clear();
  v.clear();
  for (const torch::Tensor& p : params) {
    m.push_back(torch::zeros_like(p));
    v.push_back(torch::zeros_like(p));
  }
  steps.assign(params.size(), 0);
}

void AdamState::Step(const std::vector<torch::Tensor>& params, const std::vector<bool>& frozen,
                     double learning_rate, double beta1, double beta2, double epsilon) {
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < params.size(); ++i) {
    if (frozen[i]) continue;
    const torch::Tensor& grad = params[i].grad();
    if (!grad.defined()) continue;
    const int64_t t = ++steps[i];
    m[i].mul_(beta1).add_(grad, 1.0 - beta1);
    v[i].mul_(beta2).addcmul_(grad, grad, 1.0 - beta2);
    const double correction1 = 1.0 - std::pow(beta1, double(t));
    const double correction2 = 1.0 - std::pow(beta2, double(t));
    const torch::Tensor denominator = (v[i].sqrt() / std::sqrt(correction2)).add_(epsilon);
    params[i].addcdiv_(m[i], denominator, -learning_rate / correction1);
  }
}

NamedTensor ToNamed(const std::string& name, const torch::Tensor& tensor) {
  NamedTensor out;
  out.name = name;
  const torch::Tensor t = tensor.detach().to(torch::kFloat).contiguous();
  out.shape.assign(t.sizes().begin(), t.sizes().end());
  out.values.assign(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  return out;
}

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string text = "[";
  for (size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

void CopyInto(torch::Tensor& target, const NamedTensor& source) {
  torch::NoGradGuard no_grad;
  target.copy_(
      torch::from_blob(const_cast<float*>(source.values.data()), source.shape, torch::kFloat));
}

namespace {

/// Whether `source` is the first convolution of a network with fewer stacked frames than
/// `target`'s: the same output channels and kernel, and frames.source_frames frames of
/// frames.channels_per_frame channels against frames.target_frames of them.
bool IsInflatable(const NamedTensor& source, const std::vector<int64_t>& target,
                  const TransferFrames& frames) {
  const int64_t c = frames.channels_per_frame;
  return source.name == "net.conv1.weight" && c > 0 &&
         frames.target_frames > frames.source_frames && source.shape.size() == 4 &&
         target.size() == 4 && source.shape[0] == target[0] && source.shape[2] == target[2] &&
         source.shape[3] == target[3] && source.shape[1] == c * frames.source_frames &&
         target[1] == c * frames.target_frames;
}

}  // namespace

std::set<std::string> ResolveFreshTensors(const std::vector<std::string>& names,
                                          const std::vector<std::string>& fresh) {
  // a tensor is kept fresh when an entry is its name or its module's ("net.actor.4")
  const auto kept_fresh_by = [](const std::string& name, const std::string& entry) {
    return name == entry ||
           (name.size() > entry.size() && name.compare(0, entry.size(), entry) == 0 &&
            name[entry.size()] == '.');
  };
  std::set<std::string> named;
  for (const std::string& entry : fresh) {
    bool matched = false;
    for (const std::string& name : names) {
      if (!kept_fresh_by(name, entry)) continue;
      named.insert(name);
      matched = true;
    }
    if (!matched) {
      std::set<std::string> modules;
      for (const std::string& name : names) {
        // "net.actor.4.weight" is in "net.actor.4"; "net.log_std" is a module of its own
        const std::string module = name.substr(0, name.rfind('.'));
        modules.insert(module == "net" ? name : module);
      }
      std::string listed;
      for (const std::string& module : modules) listed += (listed.empty() ? "" : ", ") + module;
      throw InputError(
          "transfer.fresh_tensors: '" + entry +
          "' names no tensor of this network; name a tensor or one of its modules: " + listed);
    }
  }
  return named;
}

TransferReport CopyMatchingTensors(const std::vector<std::string>& names,
                                   std::vector<torch::Tensor>& params,
                                   const std::vector<NamedTensor>& tensors,
                                   const TransferFrames& frames, double source_weight,
                                   const std::vector<std::string>& fresh) {
  std::map<std::string, const NamedTensor*> by_name;
  for (const NamedTensor& t : tensors) by_name[t.name] = &t;
  const std::set<std::string> keep_own = ResolveFreshTensors(names, fresh);
  TransferReport report;
  for (size_t i = 0; i < params.size(); ++i) {
    const auto it = by_name.find(names[i]);
    const std::vector<int64_t> expected(params[i].sizes().begin(), params[i].sizes().end());
    const size_t copied_before = report.copied_names.size();
    // the target's own initialisation, for the blend below
    const bool blend = source_weight < 1.0 && names[i] != "net.log_std";
    torch::Tensor initialised;
    if (blend) initialised = params[i].detach().clone();
    if (it == by_name.end()) {
      report.skipped_names.push_back(names[i] + " (not in source)");
    } else if (keep_own.count(names[i])) {
      report.skipped_names.push_back(names[i] + " (kept its initialisation)");
    } else if (it->second->shape == expected) {
      CopyInto(params[i], *it->second);
      report.copied_names.push_back(names[i]);
    } else if (IsInflatable(*it->second, expected, frames)) {
      // frames are stacked oldest first along the input channels: the source's frames are the
      // target's newest, so the target sees what the source saw and ignores the older frames
      // until it learns to use them
      torch::NoGradGuard no_grad;
      const int64_t newest = expected[1] - it->second->shape[1];
      params[i].zero_();
      torch::Tensor newest_frames = params[i].narrow(1, newest, it->second->shape[1]);
      CopyInto(newest_frames, *it->second);
      report.copied_names.push_back(names[i]);
      report.inflated_names.push_back(names[i]);
    } else {
      report.skipped_names.push_back(names[i] + " (shape " + ShapeText(it->second->shape) + " vs " +
                                     ShapeText(expected) + ")");
    }
    if (blend && report.copied_names.size() > copied_before) {
      torch::NoGradGuard no_grad;
      params[i].mul_(source_weight).add_(initialised, 1.0 - source_weight);
    }
  }
  report.copied = static_cast<int>(report.copied_names.size());
  report.skipped = static_cast<int>(report.skipped_names.size());
  return report;
}

}  // namespace internal

NetworkSummary DescribeNetwork(const NetworkOptions& options, const NetworkInput& input) {
  if (options.algo == Algo::kD3qn) {
    internal::DuelingQ network(options, input);
    return network->Describe();
  }
  internal::ActorCritic network(options, input);
  return network->Describe();
}

std::string FormatLayerTable(const NetworkSummary& summary) {
  std::ostringstream out;
  char line[200];
  std::snprintf(line, sizeof line, "%-26s %-12s %12s %12s %14s\n", "layer", "output", "weights",
                "parameters", "FLOPs/sample");
  out << line;
  for (const LayerInfo& row : summary.layers) {
    std::snprintf(line, sizeof line, "%-26s %-12s %12lld %12lld %14lld\n", row.name.c_str(),
                  row.output.c_str(), static_cast<long long>(row.weights),
                  static_cast<long long>(row.parameters), static_cast<long long>(row.flops));
    out << line;
  }
  std::snprintf(line, sizeof line, "%-26s %-12s %12s %12lld %14lld\n", "total", "", "",
                static_cast<long long>(summary.parameters), static_cast<long long>(summary.flops));
  out << line;
  return out.str();
}

}  // namespace asl::rl

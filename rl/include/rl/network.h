#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rl/options.h"

/// @file
/// Torch-free description of the actor-critic networks (the layers live in rl/src).
///
/// Layout (rppo): conv 8×8/4 → ReLU → conv 4×4/2 → ReLU → depthwise 3×3 (pad 1) → ReLU →
/// pointwise 1×1 → ReLU → entities (one per feature-map cell, with its (x, y) ∈ [-1, 1]²
/// appended) → relational block(s) [Q, K, V projections; softmax(QKᵀ/√d)·V per head; two-layer
/// ReLU MLP; residual; LayerNorm] → reduction (flatten by default) → [+ state vector] → actor
/// MLP (400 → 200, ReLU) → action mean (2), and a separate critic MLP (400 → 200) → value;
/// Gaussian with a state-independent log-std. `ppo` drops the relational block (the conv
/// features are flattened); `conv` uses a conventional 3×3 conv instead of the separable one.
/// `d3qn` (the D3QN baseline) keeps the `ppo` trunk and replaces actor and critic by a dueling
/// Q head: a value MLP → V(s) and an advantage MLP → A(s, ·) over `num_actions` discrete
/// actions, Q = V + A − mean A (layers "value.*", "advantage.*").

namespace asl::rl {

/// The input the network is built for (after frame stacking).
struct NetworkInput {
  int channels = 3;    ///< image channels (frame_stack × the Env's channels)
  int height = 60;     ///< pixels
  int width = 80;      ///< pixels
  int state_size = 0;  ///< state vector length fed to the heads (0: none)
  bool operator==(const NetworkInput&) const = default;
};

/// One row of the per-layer table.
struct LayerInfo {
  std::string name;        ///< parameter prefix, e.g. "trunk.conv1", "actor.0", "attention"
  std::string output;      ///< output shape per sample, e.g. "32×14×19"
  int64_t weights = 0;     ///< weight-tensor entries (biases excluded; the paper's Table 1)
  int64_t parameters = 0;  ///< all trainable entries (weights + biases + norms)
  int64_t flops = 0;       ///< forward FLOPs per sample, a multiply-add counted as 2
};

/// The whole network.
struct NetworkSummary {
  std::vector<LayerInfo> layers;
  int64_t parameters = 0;  ///< sum over layers (plus log_std)
  int64_t flops = 0;       ///< forward FLOPs per sample (actor and critic)
  int entities = 0;        ///< feature-map cells fed to the relational block
  int feature_size = 0;    ///< length of the vector entering the heads
};

/// Builds the network for `input` and counts its layers.
/// @throws InputError when the image is too small for the convolutions.
NetworkSummary DescribeNetwork(const NetworkOptions& options, const NetworkInput& input);

/// A fixed-width text table of `summary` (one line per layer, then the totals).
std::string FormatLayerTable(const NetworkSummary& summary);

}  // namespace asl::rl

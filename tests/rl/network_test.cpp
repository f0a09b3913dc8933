#include "rl/network.h"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

#include "network_modules.h"

namespace asl::rl {
namespace {

using internal::ActorCritic;
using internal::RelationalBlock;

TEST(RelationalBlockTest, FiniteDifferenceGradientsMatchInDoublePrecision) {
  torch::NoGradGuard outer;  // re-enabled below where gradients are wanted
  RelationalBlock block(6, 2, 3, 5);
  std::mt19937_64 rng(1);
  block->Initialize(rng);
  block->to(torch::kDouble);
  {
    torch::NoGradGuard no_grad;
    for (auto& p : block->parameters()) p.add_(torch::randn_like(p) * 0.1);  // non-trivial biases
  }
  torch::manual_seed(3);
  const torch::Tensor x0 = torch::randn({2, 4, 6}, torch::kDouble);
  const torch::Tensor projection = torch::randn({2, 4, 6}, torch::kDouble);
  auto loss_of = [&](const torch::Tensor& x) { return (block->forward(x) * projection).sum(); };

  torch::AutoGradMode enable(true);
  torch::Tensor x = x0.clone().requires_grad_(true);
  loss_of(x).backward();
  const torch::Tensor analytic_x = x.grad().clone();
  const torch::Tensor analytic_q = block->query->weight.grad().clone();
  const torch::Tensor analytic_mlp1 = block->mlp1->bias.grad().clone();

  const double h = 1e-6;
  auto numeric = [&](torch::Tensor target, const torch::Tensor& input) {
    torch::NoGradGuard no_grad;
    torch::Tensor grad = torch::zeros_like(target);
    auto flat = target.view({-1});
    auto out = grad.view({-1});
    for (int64_t i = 0; i < flat.numel(); ++i) {
      const double saved = flat[i].item<double>();
      flat[i] = saved + h;
      const double plus = loss_of(input).item<double>();
      flat[i] = saved - h;
      const double minus = loss_of(input).item<double>();
      flat[i] = saved;
      out[i] = (plus - minus) / (2 * h);
    }
    return grad;
  };
  const torch::Tensor x_copy = x0.clone();
  const torch::Tensor numeric_x = numeric(x_copy, x_copy);
  const torch::Tensor numeric_q = numeric(block->query->weight, x0);
  const torch::Tensor numeric_mlp1 = numeric(block->mlp1->bias, x0);
  EXPECT_LT((analytic_x - numeric_x).abs().max().item<double>(), 1e-7);
  EXPECT_LT((analytic_q - numeric_q).abs().max().item<double>(), 1e-7);
  EXPECT_LT((analytic_mlp1 - numeric_mlp1).abs().max().item<double>(), 1e-7);
  EXPECT_GT(analytic_q.abs().max().item<double>(), 1e-3);  // gradients are not trivially zero
}

TEST(RelationalBlockTest, AttentionIsPermutationEquivariant) {
  RelationalBlock block(6, 2, 3, 5);
  std::mt19937_64 rng(2);
  block->Initialize(rng);
  torch::NoGradGuard no_grad;
  torch::manual_seed(4);
  const torch::Tensor x = torch::randn({1, 5, 6});
  const torch::Tensor order = torch::tensor({3, 0, 4, 1, 2}, torch::kLong);
  const torch::Tensor y = block->forward(x);
  const torch::Tensor y_permuted = block->forward(x.index_select(1, order));
  EXPECT_TRUE(torch::allclose(y.index_select(1, order), y_permuted, 1e-5, 1e-6));
}

struct Variant {
  Algo algo;
  EntityReduction reduction;
  int state_size;
  int feature_size;  // 6×8 entities at 80×60
};

class NetworkShapeTest : public ::testing::TestWithParam<Variant> {};

TEST_P(NetworkShapeTest, OutputShapes) {
  const Variant v = GetParam();
  NetworkOptions options;
  options.algo = v.algo;
  options.reduction = v.reduction;
  const NetworkInput input{.channels = 3, .height = 60, .width = 80, .state_size = v.state_size};
  ActorCritic net(options, input);
  std::mt19937_64 rng(1);
  net->Initialize(rng);
  torch::NoGradGuard no_grad;
  const auto out =
      net->forward(torch::rand({4, 3, 60, 80}),
                   v.state_size > 0 ? torch::rand({4, v.state_size}) : torch::Tensor());
  EXPECT_EQ(out.mean.sizes(), (std::vector<int64_t>{4, 2}));
  EXPECT_EQ(out.value.sizes(), (std::vector<int64_t>{4}));
  EXPECT_EQ(net->feature_size, v.feature_size);
  EXPECT_EQ(net->conv2_h, 6);
  EXPECT_EQ(net->conv2_w, 8);
  // the actor's last layer has gain 0.01: initial means are near zero
  EXPECT_LT(out.mean.abs().max().item<double>(), 0.2);
}

INSTANTIATE_TEST_SUITE_P(
    Variants, NetworkShapeTest,
    ::testing::Values(Variant{Algo::kRppo, EntityReduction::kFlatten, 2, 48 * 66 + 2},
                      Variant{Algo::kRppo, EntityReduction::kMaxPool, 0, 66},
                      Variant{Algo::kConv, EntityReduction::kMeanPool, 2, 66 + 2},
                      Variant{Algo::kPpo, EntityReduction::kFlatten, 0, 48 * 64}));

const LayerInfo& Row(const NetworkSummary& summary, const std::string& name) {
  for (const LayerInfo& row : summary.layers) {
    if (row.name == name) return row;
  }
  ADD_FAILURE() << "no layer " << name;
  return summary.layers.front();
}

TEST(NetworkSummaryTest, Table1WeightCounts) {
  const NetworkInput input{.channels = 3, .height = 60, .width = 80, .state_size = 2};
  NetworkOptions rppo;
  NetworkOptions conv;
  conv.algo = Algo::kConv;
  const NetworkSummary separable = DescribeNetwork(rppo, input);
  const NetworkSummary conventional = DescribeNetwork(conv, input);
  // the paper's Table 1: 64·9 + 64·64 = 4,672 weights vs 64·64·9 = 36,864
  EXPECT_EQ(Row(separable, "conv3_depthwise").weights + Row(separable, "conv3_pointwise").weights,
            4672);
  EXPECT_EQ(Row(conventional, "conv3").weights, 36864);
  EXPECT_EQ(Row(separable, "conv1").weights, 32 * 3 * 64);
  EXPECT_EQ(Row(separable, "conv1").parameters, 32 * 3 * 64 + 32);
  EXPECT_EQ(Row(separable, "conv1").flops, 2LL * 32 * 14 * 19 * 3 * 64);
  EXPECT_EQ(Row(separable, "actor.0").parameters, (48 * 66 + 2) * 400 + 400);

  // the summed parameter count equals what torch holds
  ActorCritic net(rppo, input);
  int64_t torch_count = 0;
  for (const auto& p : net->parameters()) torch_count += p.numel();
  EXPECT_EQ(separable.parameters, torch_count);
  EXPECT_THAT(FormatLayerTable(separable), ::testing::HasSubstr("relational.0.attention"));
}

TEST(NetworkSummaryTest, TooSmallImageIsAnInputError) {
  const NetworkInput tiny{.channels = 3, .height = 16, .width = 16};
  EXPECT_THROW(DescribeNetwork(NetworkOptions{}, tiny), InputError);
}

}  // namespace
}  // namespace asl::rl

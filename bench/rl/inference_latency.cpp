// Table 1 and Fig. 10 of the paper: weights, FLOPs and prediction time of the conventional
// (`conv`) vs the depthwise-separable (`rppo`) network, with `ppo` (no relational block)
// beside them, all in one process on one observation size (80×60 RGB, no state).
//
//   rl_inference_latency [--rounds R] [--min-ms M] [--threads T]
//
// Times Agent::Act (the no-grad inference the trainer and Policy use) for batch 1 and batch 8.
// The networks are timed in interleaved rounds (rppo, conv, ppo, rppo, ...), each round for at
// least M ms per network and batch, so that a change in machine load hits all three alike; the
// figure per network is the median over rounds of the mean time per call. Prints one JSON
// object with the counts, the times, their ratios to rppo and the load average before/after.

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rl/network.h"
#include "rl/options.h"

#include "agent.h"

namespace {

using Clock = std::chrono::steady_clock;

std::string LoadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  file >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct Subject {
  std::string name;
  std::unique_ptr<asl::rl::internal::Agent> agent;
  asl::rl::NetworkSummary summary;
  std::vector<double> batch1_ms;  // per round
  std::vector<double> batch8_ms;
};

// Mean ms per Act call over at least `min_ms` of calls (and at least 3 calls).
double TimeAct(asl::rl::internal::Agent& agent, const std::vector<float>& images, int batch,
               double min_ms) {
  std::vector<float> mean(static_cast<size_t>(2 * batch));
  std::vector<float> value(static_cast<size_t>(batch));
  agent.Act(images.data(), nullptr, batch, mean.data(), value.data());  // warm the caches
  int calls = 0;
  const Clock::time_point start = Clock::now();
  double elapsed_ms = 0.0;
  while (calls < 3 || elapsed_ms < min_ms) {
    agent.Act(images.data(), nullptr, batch, mean.data(), value.data());
    ++calls;
    elapsed_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  }
  return elapsed_ms / calls;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace asl::rl;
  int rounds = 7;
  double min_ms = 300.0;
  int threads = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << flag << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (flag == "--rounds")
      rounds = std::max(1, std::stoi(next()));
    else if (flag == "--min-ms")
      min_ms = std::stod(next());
    else if (flag == "--threads")
      threads = std::max(1, std::stoi(next()));
    else {
      std::cerr << "unknown flag " << flag << "\n";
      return 2;
    }
  }
  const std::string load_before = LoadAverage();
  internal::Agent::SetThreads(threads);

  const NetworkInput input{.channels = 3, .height = 60, .width = 80, .state_size = 0};
  std::vector<Subject> subjects;
  for (const Algo algo : {Algo::kRppo, Algo::kConv, Algo::kPpo}) {
    NetworkOptions network;
    network.algo = algo;
    Subject subject;
    subject.name = ToString(algo);
    subject.agent = std::make_unique<internal::Agent>(network, PpoOptions{}, input, 1);
    subject.summary = subject.agent->Describe();
    subjects.push_back(std::move(subject));
  }

  // one fixed pseudo-random image batch in [0, 1] (the values do not change the cost)
  std::vector<float> images(static_cast<size_t>(8 * 3 * 60 * 80));
  uint32_t state = 12345;
  for (float& x : images) {
    state = state * 1664525u + 1013904223u;
    x = static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
  }

  for (int round = 0; round < rounds; ++round) {
    for (Subject& subject : subjects) {
      subject.batch1_ms.push_back(TimeAct(*subject.agent, images, 1, min_ms));
      subject.batch8_ms.push_back(TimeAct(*subject.agent, images, 8, min_ms));
    }
  }

  const double rppo_b1 = Median(subjects[0].batch1_ms);
  const double rppo_b8 = Median(subjects[0].batch8_ms);
  nlohmann::json networks = nlohmann::json::object();
  for (const Subject& subject : subjects) {
    nlohmann::json layers = nlohmann::json::array();
    int64_t weights = 0;
    for (const LayerInfo& layer : subject.summary.layers) {
      layers.push_back({{"name", layer.name},
                        {"output", layer.output},
                        {"weights", layer.weights},
                        {"parameters", layer.parameters},
                        {"flops", layer.flops}});
      weights += layer.weights;
    }
    const double b1 = Median(subject.batch1_ms);
    const double b8 = Median(subject.batch8_ms);
    networks[subject.name] = {
        {"weights", weights},
        {"parameters", subject.summary.parameters},
        {"flops_per_sample", subject.summary.flops},
        {"batch1_ms", b1},
        {"batch8_ms", b8},
        {"batch8_ms_per_sample", b8 / 8.0},
        {"batch1_vs_rppo", b1 / rppo_b1},
        {"batch8_vs_rppo", b8 / rppo_b8},
        {"batch1_ms_rounds", subject.batch1_ms},
        {"layers", layers},
    };
  }
  const nlohmann::json result = {
      {"input", "3x60x80, no state"},
      {"threads", threads},
      {"rounds", rounds},
      {"min_ms_per_measurement", min_ms},
      {"load_average_before", load_before},
      {"load_average_after", LoadAverage()},
      {"networks", networks},
  };
  std::cout << result.dump(2) << "\n";
  return 0;
}

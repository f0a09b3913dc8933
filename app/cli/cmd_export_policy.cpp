// asl export-policy: a checkpoint without its optimiser state, to ship or share a policy.
#include <filesystem>

#include "app/cli/cli.h"
#include "rl/checkpoint.h"
#include "rl/exploration_run.h"
#include "rl/policy.h"

namespace asl::cli {
namespace {

int RunExportPolicy(Arguments& arguments) {
  const bool json_output = arguments.Switch("--json");
  const bool average = arguments.Switch("--ema");
  const std::filesystem::path from =
      arguments.String("--from", "the checkpoint to export, e.g. runs/simple-rppo/checkpoint.ckpt");
  const std::filesystem::path out =
      arguments.String("--out", "the policy file to write, e.g. assets/policies/rppo.ckpt");
  arguments.Finish();
  if (std::filesystem::exists(out) && std::filesystem::equivalent(from, out)) {
    throw InputError("asl export-policy: --out " + out.string() +
                     " is the --from checkpoint itself; write the policy to another file");
  }

  rl::Checkpoint checkpoint = rl::LoadCheckpoint(from);
  // acting and fine-tuning need the network only ("net.*"); the optimiser moments ("adam.*")
  // are two more copies of the weights and only matter to --resume. With --ema the moving
  // average ("ema.net.*") becomes the policy's network.
  const std::string prefix = average ? rl::kAverageTensorPrefix + "net." : "net.";
  std::vector<rl::NamedTensor> kept;
  int dropped = 0;
  size_t kept_values = 0;
  for (rl::NamedTensor& tensor : checkpoint.tensors) {
    if (tensor.name.rfind(prefix, 0) == 0) {
      if (average) tensor.name.erase(0, rl::kAverageTensorPrefix.size());
      kept_values += tensor.values.size();
      kept.push_back(std::move(tensor));
    } else {
      ++dropped;
    }
  }
  if (kept.empty() && average) {
    throw InputError("asl export-policy: " + from.string() +
                     " keeps no moving average of its weights (ema.net.*); train with "
                     "--ema-decay 0.99 to keep one, or drop --ema");
  }
  if (kept.empty()) {
    throw InputError("asl export-policy: " + from.string() +
                     " holds no network tensors (net.*); is it a policy checkpoint?");
  }
  checkpoint.tensors = std::move(kept);
  // the run's env travels with the policy (its camera above all), since run.json stays behind;
  // a training checkpoint records it itself, an older one takes it from its run.json
  const std::filesystem::path run_json = from.parent_path() / rl::ExplorationRun::kFileName;
  const bool env_from_run = checkpoint.env.is_null() && std::filesystem::exists(run_json);
  if (env_from_run) {
    checkpoint.env = rl::EnvOptionsToJson(rl::LoadExplorationRun(from.parent_path()).env);
  }
  rl::SaveCheckpoint(out, checkpoint);

  const nlohmann::json summary = {
      {"from", from.string()},
      {"out", out.string()},
      {"algo", rl::ToString(checkpoint.options.network.algo)},
      {"tensors_kept", checkpoint.tensors.size()},
      {"tensors_dropped", dropped},
      {"weights",
       rl::ToString(average ? rl::PolicyWeights::kAverage : rl::PolicyWeights::kTrained)},
      {"parameters", kept_values},
      {"bytes", std::filesystem::file_size(out)},
      {"env_steps", checkpoint.progress.env_steps},
      {"updates", checkpoint.progress.updates},
      {"env", env_from_run ? run_json.string()
                           : (checkpoint.env.is_null() ? "none: the defaults, by the observations"
                                                       : "kept from " + from.string())},
  };
  if (json_output) {
    PrintJson(summary);
  } else {
    std::printf(
        "wrote %s: %zu network tensors (%zu parameters%s), %d other tensors dropped, "
        "trained for %lld env steps\n",
        out.string().c_str(), checkpoint.tensors.size(), kept_values,
        average ? ", the moving average" : "", dropped,
        static_cast<long long>(checkpoint.progress.env_steps));
  }
  return 0;
}

const bool registered = RegisterCommand(
    {"export-policy", "write a checkpoint without its optimiser state (to ship a policy)",
     "asl export-policy --from CKPT --out FILE [--ema] [--json]\n"
     "  Keeps the network weights, the options, the observation layout, the progress and\n"
     "  the env it was trained in (camera, reward; an older checkpoint's from its run.json);\n"
     "  drops the Adam moments (a third of the size). The result drives `asl eval`, `asl\n"
     "  explore` and the app, and is a valid --from for `asl finetune`; it cannot be resumed.\n"
     "  --ema writes the moving average of the weights (trained with --ema-decay) instead.",
     RunExportPolicy});

}  // namespace
}  // namespace asl::cli

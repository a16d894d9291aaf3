// docksim agents — policy files: a trained deterministic policy that numpy can run directly.
//
// An uncompressed .npz (npz.h; np.load(path)) holding
//   header                   uint8 [n]: UTF-8 JSON (json.loads(z["header"].tobytes())), below
//   obs_mean, obs_var        float64 [obs_size]: the observation normalisation statistics
//   policy.layers.<i>.weight float32 [out, in]  (i = 0 .. L-1)
//   policy.layers.<i>.bias   float32 [out]
// header: {"format": "docksim-policy", "version": 1, "algorithm": "td3" | "sac" | "ppo",
//   "observation_space": {"names": [...], "low": [...], "high": [...]}, "action_space": {...},
//   "normalization": {"enabled": bool, "epsilon": 1e-8, "clip": 10.0},
//   "network": {"layers": [in, h_1, ..., out], "activations": ["relu", ..., "tanh"]},
//   "action": {"take": A, "squash": "clip" | "tanh"},
//   "scenario": {"file": path as given to train (relative to its working directory, or absolute),
//                "relative_to_policy": the same file's path from the policy file's directory
//                (absent in older files), "sha256": hex of the file's bytes}, "training": {...}}
// find_policy_scenario (policy_scenario.h) uses them to evaluate a policy from any directory.
// The policy: x = clip((obs - obs_mean) / sqrt(obs_var + epsilon), ±clip) if enabled, else obs;
// for each layer x = act_i(W_i x + b_i); a = x[:take]; then clip(a, -1, 1) or tanh(a). TD3: the
// actor (tanh output), SAC: tanh of the mean half of the trunk, PPO: the clipped Gaussian mean.
// agents/README.md has the numpy snippet (tested by tests/agents/test_policy_file.cpp).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "docksim/env.h"
#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/serialize.h"
#include "docksim/agents/obs_normalizer.h"

namespace docksim::agents {

struct PolicyFile {
  std::string algorithm;                 // "td3", "sac" or "ppo"
  Box observation_space, action_space;
  bool normalize = false;                // observation normalisation on/off
  double norm_epsilon = 1e-8, norm_clip = 10.0;
  std::vector<double> obs_mean, obs_var;  // [obs_size] (mean 0, var 1 when disabled)
  nn::MlpDef net;                        // input = obs size, output = take (TD3, PPO) or 2·take (SAC)
  std::vector<nn::NamedTensor> tensors;  // policy.layers.<i>.weight [out, in] / .bias [out, 1]
  int action_take = 0;                   // leading outputs that are the action
  std::string squash = "clip";           // "clip" or "tanh"
  std::string scenario_file, scenario_sha256;
  std::string scenario_relative_to_policy;  // from the policy file's directory ("" in older files)
  nlohmann::json training = nlohmann::json::object();  // provenance (seed, steps, config)
};

const char* activation_name(nn::Activation a);

// Writes atomically. Throws std::runtime_error on I/O failure.
void save_policy(const std::string& path, const PolicyFile& p);
// Reads and checks everything (header keys, network, every tensor's shape, statistics).
// Throws LoadError "path: key: problem (got X, expected Y)".
PolicyFile load_policy(const std::string& path);

// Checks that a policy fits an environment: observation and action sizes and names (LoadError
// naming the first difference). Returns warnings (different bounds, different scenario file
// content, with the keys where the two files differ when the trained-on file is found beside
// scenario_file) for the caller to print. A scenario file that differs from the trained-on one
// only in name, description, outputs and task.reward (the same task with another reward, e.g.
// paper-2d-shaped.yaml against paper-2d.yaml) is not a warning: a note appended to *notes.
std::vector<std::string> check_policy_fits(const PolicyFile& p, const Box& obs, const Box& act,
                                           const std::string& scenario_file, const std::string& policy_path,
                                           std::vector<std::string>* notes = nullptr);

// Runs a policy (float32, deterministic).
class PolicyNet {
 public:
  explicit PolicyNet(PolicyFile file);
  const PolicyFile& file() const { return file_; }
  // obs [obs_size, B] raw -> actions [A, B] in [-1, 1].
  void act(const nn::Matrix& obs, nn::Matrix& actions);
  std::vector<double> act(std::span<const float> obs);

 private:
  PolicyFile file_;
  ObsNormalizer norm_;
  nn::Mlp net_;
  nn::Matrix x_, a_;
};

}  // namespace docksim::agents

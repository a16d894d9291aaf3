#include "docksim/agents/policy_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "docksim/agents/algorithms.h"
#include "docksim/error.h"
#include "docksim/agents/npz.h"
#include "docksim/agents/policy_scenario.h"
#include "docksim/scenario.h"
#include "docksim/agents/sha256.h"

namespace docksim::agents {

namespace {

using nlohmann::json;

json box_json(const Box& b) { return {{"names", b.names}, {"low", b.low}, {"high", b.high}}; }

std::string weight_name(std::size_t i) { return fmt::format("policy.layers.{}.weight", i); }
std::string bias_name(std::size_t i) { return fmt::format("policy.layers.{}.bias", i); }

// Reading the header: every missing or mistyped key is a LoadError naming its path.
struct HeaderReader {
  const std::string& file;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw LoadError({file, 0, 0}, key, problem);
  }
  const json& at(const json& j, const std::string& key, const std::string& path, json::value_t type) const {
    if (!j.is_object() || !j.contains(key)) fail(path, "missing key");
    const json& v = j.at(key);
    const bool ok = type == json::value_t::number_float ? v.is_number() : v.type() == type ||
                    (type == json::value_t::number_integer && v.is_number_unsigned());
    if (!ok) fail(path, fmt::format("wrong type (got {}, expected {})", v.type_name(), json(type).type_name()));
    return v;
  }
  std::string str(const json& j, const std::string& key, const std::string& path) const {
    return at(j, key, path, json::value_t::string).get<std::string>();
  }
  Box box(const json& j, const std::string& path) const {
    Box b;
    try {
      b.names = at(j, "names", path + ".names", json::value_t::array).get<std::vector<std::string>>();
      b.low = at(j, "low", path + ".low", json::value_t::array).get<std::vector<float>>();
      b.high = at(j, "high", path + ".high", json::value_t::array).get<std::vector<float>>();
    } catch (const json::exception& e) {
      fail(path, fmt::format("invalid space ({})", e.what()));
    }
    if (b.low.size() != b.names.size() || b.high.size() != b.names.size())
      fail(path, fmt::format("names, low and high differ in size (got {}, {}, {})", b.names.size(), b.low.size(),
                             b.high.size()));
    return b;
  }
};

nn::Activation parse_activation(const std::string& s, const HeaderReader& r, const std::string& path) {
  if (s == "relu") return nn::Activation::kReLU;
  if (s == "tanh") return nn::Activation::kTanh;
  if (s == "identity") return nn::Activation::kIdentity;
  r.fail(path, fmt::format("unknown activation (got '{}', expected relu, tanh or identity)", s));
}

}  // namespace

static PolicyFile read_policy(const std::string& path);

const char* activation_name(nn::Activation a) {
  switch (a) {
    case nn::Activation::kReLU: return "relu";
    case nn::Activation::kTanh: return "tanh";
    case nn::Activation::kIdentity: return "identity";
  }
  return "?";
}

namespace {

// The scenario's path from the policy file's directory (both made absolute from the working
// directory the training ran in), so the policy finds its scenario from anywhere.
std::string scenario_relative_to(const std::string& scenario_file, const std::string& policy_path) {
  if (scenario_file.empty()) return "";
  const std::filesystem::path from = std::filesystem::absolute(policy_path).parent_path().lexically_normal();
  return std::filesystem::absolute(scenario_file).lexically_normal().lexically_relative(from).string();
}

}  // namespace

void save_policy(const std::string& path, const PolicyFile& p) {
  std::vector<std::int64_t> layers = {p.net.input_size};
  std::vector<std::string> acts;
  for (auto h : p.net.hidden_sizes) {
    layers.push_back(h);
    acts.push_back(activation_name(p.net.hidden_activation));
  }
  layers.push_back(p.net.output_size);
  acts.push_back(activation_name(p.net.output_activation));
  const json header = {
      {"format", "docksim-policy"}, {"version", 1}, {"algorithm", p.algorithm},
      {"observation_space", box_json(p.observation_space)}, {"action_space", box_json(p.action_space)},
      {"normalization", {{"enabled", p.normalize}, {"epsilon", p.norm_epsilon}, {"clip", p.norm_clip}}},
      {"network", {{"layers", layers}, {"activations", acts}}},
      {"action", {{"take", p.action_take}, {"squash", p.squash}}},
      {"scenario", {{"file", p.scenario_file}, {"relative_to_policy", scenario_relative_to(p.scenario_file, path)},
                    {"sha256", p.scenario_sha256}}},
      {"training", p.training}};
  const std::string text = header.dump(1);
  std::vector<NpyArray> arrays;
  arrays.push_back(NpyArray::u8("header", {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}));
  arrays.push_back(NpyArray::f64("obs_mean", {static_cast<std::int64_t>(p.obs_mean.size())}, p.obs_mean));
  arrays.push_back(NpyArray::f64("obs_var", {static_cast<std::int64_t>(p.obs_var.size())}, p.obs_var));
  for (const auto& t : p.tensors) {
    if (t.name.ends_with(".bias")) arrays.push_back(NpyArray::f32(t.name, {t.rows}, t.data));
    else arrays.push_back(NpyArray::f32(t.name, {t.rows, t.cols}, t.data, true));
  }
  write_npz(path, arrays);
}

PolicyFile load_policy(const std::string& path) {
  try {
    return read_policy(path);
  } catch (const nlohmann::json::exception& e) {  // a header value of the wrong type
    throw LoadError({path, 0, 0}, "header", fmt::format("invalid header ({})", e.what()));
  }
}

static PolicyFile read_policy(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw LoadError({path, 0, 0}, "", "no such policy file");
  const std::vector<NpyArray> arrays = read_npz(path);
  std::map<std::string, const NpyArray*> by_name;
  for (const auto& a : arrays) by_name[a.name] = &a;
  const HeaderReader r{path};
  if (!by_name.count("header")) r.fail("header", "array missing: not a docksim policy file");
  json h;
  try {
    const auto& b = by_name["header"]->bytes;
    h = json::parse(std::string(b.begin(), b.end()));
  } catch (const json::exception& e) {
    r.fail("header", fmt::format("invalid JSON ({})", e.what()));
  }
  if (r.str(h, "format", "header.format") != "docksim-policy")
    r.fail("header.format", fmt::format("not a docksim policy (got '{}', expected 'docksim-policy')", h["format"].get<std::string>()));
  const auto version = r.at(h, "version", "header.version", json::value_t::number_integer).get<int>();
  if (version != 1) r.fail("header.version", fmt::format("unsupported version (got {}, expected 1)", version));

  PolicyFile p;
  p.algorithm = r.str(h, "algorithm", "header.algorithm");
  if (!is_algorithm(p.algorithm))
    r.fail("header.algorithm", fmt::format("unknown algorithm (got '{}', expected {})", p.algorithm, algorithm_choices()));
  p.observation_space = r.box(r.at(h, "observation_space", "header.observation_space", json::value_t::object),
                              "header.observation_space");
  p.action_space = r.box(r.at(h, "action_space", "header.action_space", json::value_t::object), "header.action_space");
  const json& norm = r.at(h, "normalization", "header.normalization", json::value_t::object);
  p.normalize = r.at(norm, "enabled", "header.normalization.enabled", json::value_t::boolean).get<bool>();
  p.norm_epsilon = r.at(norm, "epsilon", "header.normalization.epsilon", json::value_t::number_float).get<double>();
  p.norm_clip = r.at(norm, "clip", "header.normalization.clip", json::value_t::number_float).get<double>();

  // Network: sizes and activations, consistent with the spaces.
  const json& net = r.at(h, "network", "header.network", json::value_t::object);
  const auto layers = r.at(net, "layers", "header.network.layers", json::value_t::array).get<std::vector<std::int64_t>>();
  const auto acts = r.at(net, "activations", "header.network.activations", json::value_t::array).get<std::vector<std::string>>();
  if (layers.size() < 2 || acts.size() != layers.size() - 1)
    r.fail("header.network", fmt::format("layers and activations do not match (got {} sizes and {} activations, "
                                         "expected one activation per layer)", layers.size(), acts.size()));
  for (std::size_t i = 0; i < layers.size(); ++i)
    if (layers[i] < 1) r.fail(fmt::format("header.network.layers[{}]", i), fmt::format("size must be >= 1 (got {})", layers[i]));
  p.net.input_size = layers.front();
  p.net.output_size = layers.back();
  p.net.hidden_sizes.assign(layers.begin() + 1, layers.end() - 1);
  p.net.output_activation = parse_activation(acts.back(), r, "header.network.activations");
  if (acts.size() > 1) p.net.hidden_activation = parse_activation(acts[0], r, "header.network.activations");
  for (std::size_t i = 1; i + 1 < acts.size(); ++i)
    if (acts[i] != acts[0])
      r.fail(fmt::format("header.network.activations[{}]", i),
             fmt::format("hidden layers must share one activation (got '{}', expected '{}')", acts[i], acts[0]));
  const std::size_t D = p.observation_space.size(), A = p.action_space.size();
  if (static_cast<std::size_t>(p.net.input_size) != D)
    r.fail("header.network.layers[0]", fmt::format("input size differs from the observation space (got {}, expected {})",
                                                   p.net.input_size, D));
  const json& action = r.at(h, "action", "header.action", json::value_t::object);
  p.action_take = r.at(action, "take", "header.action.take", json::value_t::number_integer).get<int>();
  p.squash = r.str(action, "squash", "header.action.squash");
  if (static_cast<std::size_t>(p.action_take) != A)
    r.fail("header.action.take", fmt::format("differs from the action space (got {}, expected {})", p.action_take, A));
  if (p.action_take > p.net.output_size)
    r.fail("header.action.take", fmt::format("more actions than network outputs (got {}, expected <= {})",
                                             p.action_take, p.net.output_size));
  if (p.squash != "clip" && p.squash != "tanh")
    r.fail("header.action.squash", fmt::format("unknown squash (got '{}', expected clip or tanh)", p.squash));
  if (h.contains("scenario") && h["scenario"].is_object()) {
    p.scenario_file = h["scenario"].value("file", "");
    p.scenario_sha256 = h["scenario"].value("sha256", "");
    p.scenario_relative_to_policy = h["scenario"].value("relative_to_policy", "");  // "" before version 1.1
  }
  if (h.contains("training")) p.training = h["training"];

  // Arrays: statistics, then every tensor with its exact shape; nothing else.
  auto need = [&](const std::string& name, DType t, const std::vector<std::int64_t>& shape) -> const NpyArray& {
    if (!by_name.count(name))
      r.fail(name, fmt::format("tensor missing (expected shape {})", fmt::join(shape, "x")));
    const NpyArray& a = *by_name[name];
    if (a.dtype != t) r.fail(name, fmt::format("dtype mismatch (got {}, expected {})", npy_descr(a.dtype), npy_descr(t)));
    if (a.shape.size() != shape.size())
      r.fail(name, fmt::format("dimensions mismatch (got shape {}, expected {})", fmt::join(a.shape, "x"), fmt::join(shape, "x")));
    for (std::size_t k = 0; k < shape.size(); ++k)
      if (a.shape[k] != shape[k])
        r.fail(name, fmt::format("{} mismatch (got {}, expected {})", k == 0 ? "rows" : "cols", a.shape[k], shape[k]));
    return a;
  };
  p.obs_mean = need("obs_mean", DType::kF64, {static_cast<std::int64_t>(D)}).as_f64();
  p.obs_var = need("obs_var", DType::kF64, {static_cast<std::int64_t>(D)}).as_f64();
  for (std::size_t i = 0; i < D; ++i)
    if (!std::isfinite(p.obs_mean[i]) || !(p.obs_var[i] >= 0) || !std::isfinite(p.obs_var[i]))
      r.fail("obs_var", fmt::format("non-finite or negative statistics at index {}", i));
  std::size_t expected_arrays = 3;
  for (std::size_t i = 0; i + 1 < layers.size(); ++i) {
    const NpyArray& w = need(weight_name(i), DType::kF32, {layers[i + 1], layers[i]});
    if (!w.fortran_order && layers[i + 1] > 1 && layers[i] > 1)
      r.fail(weight_name(i), "expected Fortran (column-major) order");
    const NpyArray& b = need(bias_name(i), DType::kF32, {layers[i + 1]});
    p.tensors.push_back({weight_name(i), layers[i + 1], layers[i], w.as_f32()});
    p.tensors.push_back({bias_name(i), layers[i + 1], 1, b.as_f32()});
    expected_arrays += 2;
  }
  if (arrays.size() != expected_arrays)
    for (const auto& a : arrays)
      if (a.name != "header" && a.name != "obs_mean" && a.name != "obs_var" &&
          std::none_of(p.tensors.begin(), p.tensors.end(), [&](const nn::NamedTensor& t) { return t.name == a.name; }))
        r.fail(a.name, fmt::format("unexpected array (shape {})", fmt::join(a.shape, "x")));
  for (const auto& t : p.tensors)
    for (float v : t.data)
      if (!std::isfinite(v)) r.fail(t.name, "non-finite weight");
  return p;
}

namespace {

// Keys of a scenario that change neither the physics, the starts nor the success test.
bool reward_or_label(const std::string& key) {
  auto under = [&](const std::string& section) { return key == section || key.rfind(section + ".", 0) == 0; };
  return key == "name" || key == "description" || under("outputs") || under("task.reward");
}

// Where the scenario the policy was trained on (found as find_policy_scenario does, with its
// recorded content) differs from scenario_file; empty if it is not found, not in scenario_file's
// directory (relative paths would not compare) or unreadable.
std::vector<std::string> trained_scenario_differences(const PolicyFile& p, const std::string& policy_path,
                                                      const std::string& scenario_file) {
  namespace fs = std::filesystem;
  try {
    const std::string trained = find_policy_scenario(p, policy_path);
    if (fs::absolute(trained).lexically_normal().parent_path() !=
        fs::absolute(scenario_file).lexically_normal().parent_path())
      return {};
    return scenario_differences(trained, scenario_file);
  } catch (const LoadError&) {
    return {};
  }
}

}  // namespace

std::vector<std::string> check_policy_fits(const PolicyFile& p, const Box& obs, const Box& act,
                                           const std::string& scenario_file, const std::string& policy_path,
                                           std::vector<std::string>* notes) {
  auto check = [&](const Box& want, const Box& got, const char* what) {
    if (got.size() != want.size())
      throw LoadError({policy_path, 0, 0}, std::string(what) + "_space",
                      fmt::format("{} size does not fit the scenario {} (got {}, expected {})", what, scenario_file,
                                  got.size(), want.size()));
    for (std::size_t i = 0; i < want.size(); ++i)
      if (got.names[i] != want.names[i])
        throw LoadError({policy_path, 0, 0}, fmt::format("{}_space.names[{}]", what, i),
                        fmt::format("{} names differ from the scenario's (got '{}', expected '{}')", what,
                                    got.names[i], want.names[i]));
  };
  check(obs, p.observation_space, "observation");
  check(act, p.action_space, "action");
  std::vector<std::string> warnings;
  if (p.observation_space.low != obs.low || p.observation_space.high != obs.high)
    warnings.push_back(fmt::format("{}: the observation bounds differ from those of {}", policy_path, scenario_file));
  std::error_code ec;
  if (!p.scenario_sha256.empty() && std::filesystem::is_regular_file(scenario_file, ec) &&
      sha256_file(scenario_file) != p.scenario_sha256) {
    const std::vector<std::string> diff = trained_scenario_differences(p, policy_path, scenario_file);
    if (!diff.empty() && std::all_of(diff.begin(), diff.end(), reward_or_label)) {
      if (notes)
        notes->push_back(fmt::format("{}: trained on {}, which differs from {} only in {}: the same task with "
                                     "another reward (the returns here are not its training's)",
                                     policy_path, p.scenario_file, scenario_file, fmt::join(diff, ", ")));
    } else {
      warnings.push_back(fmt::format("{}: trained on a scenario file with other content ({}, sha256 {}) than {}{}",
                                     policy_path, p.scenario_file, p.scenario_sha256.substr(0, 12), scenario_file,
                                     diff.empty() ? "" : fmt::format(" (they differ in {})", fmt::join(diff, ", "))));
    }
  }
  return warnings;
}

PolicyNet::PolicyNet(PolicyFile file)
    : file_(std::move(file)), norm_(file_.observation_space.size(), file_.normalize, file_.norm_epsilon, file_.norm_clip),
      net_(file_.net) {
  norm_.stats().mean = file_.obs_mean;
  norm_.stats().var = file_.obs_var;
  nn::load_tensors(file_.tensors, net_.tensors("policy."));
}

void PolicyNet::act(const nn::Matrix& obs, nn::Matrix& actions) {
  norm_.normalize(obs, x_);
  const auto y = net_.forward(x_);
  actions = y.topRows(file_.action_take);
  if (file_.squash == "tanh") actions = actions.array().tanh().matrix();
  else actions = actions.cwiseMax(-1.0f).cwiseMin(1.0f);
}

std::vector<double> PolicyNet::act(std::span<const float> obs) {
  const nn::Matrix o = nn::ConstMatMap<float>(obs.data(), static_cast<nn::Index>(obs.size()), 1);
  act(o, a_);
  return std::vector<double>(a_.data(), a_.data() + a_.size());
}

}  // namespace docksim::agents

#include "docksim/agents/agent.h"

#include <limits>
#include <stdexcept>

#include "docksim/agents/nn/serialize.h"

namespace docksim::agents {

std::vector<double> Agent::take_losses() {
  if (last_losses_.size() != loss_names().size())
    last_losses_.assign(loss_names().size(), std::numeric_limits<double>::quiet_NaN());
  if (loss_count_ > 0)
    for (std::size_t i = 0; i < last_losses_.size() && i < loss_sum_.size(); ++i)
      last_losses_[i] = loss_sum_[i] / static_cast<double>(loss_count_);
  loss_sum_.assign(last_losses_.size(), 0.0);
  loss_count_ = 0;
  return last_losses_;
}

void Agent::set_data_parallel(DataParallel*) {
  throw std::invalid_argument("data-parallel training over MPI ranks is implemented for PPO only (got " + algorithm() +
                              "): train " + algorithm() + " in one process, or run several seeds as a sweep");
}

void Agent::both(const std::function<void()>& a, const std::function<void()>& b) {
  const nn::SplitScope no_split(nullptr);
  if (!pool_ || pool_->size() < 2) {
    a();
    b();
    return;
  }
  pool_->run(2, [&](int i) { i == 0 ? a() : b(); });
}

void Agent::record_losses(std::initializer_list<double> values) {
  if (loss_sum_.size() != values.size()) loss_sum_.assign(values.size(), 0.0);
  std::size_t i = 0;
  for (double v : values) loss_sum_[i++] += v;
  ++loss_count_;
}

void Agent::save_common(Archive& ar) const {
  ar.put_f64("agent.obs_mean", norm_.stats().mean);
  ar.put_f64("agent.obs_var", norm_.stats().var);
  ar.put_f64("agent.loss_sum", loss_sum_);
  ar.put_f64("agent.last_losses", last_losses_);
  ar.meta["agent"]["obs_count"] = norm_.stats().count;
  ar.meta["agent"]["loss_count"] = loss_count_;
}

void Agent::load_common(const Archive& ar) {
  const std::size_t D = norm_.stats().mean.size();
  norm_.stats().mean = ar.get_f64("agent.obs_mean", D);
  norm_.stats().var = ar.get_f64("agent.obs_var", D);
  norm_.stats().count = ar.meta.at("agent").at("obs_count").get<double>();
  loss_sum_ = ar.get_f64("agent.loss_sum", static_cast<std::size_t>(ar.get("agent.loss_sum").count()));
  loss_count_ = ar.meta.at("agent").at("loss_count").get<std::int64_t>();
  last_losses_ = ar.get_f64("agent.last_losses", static_cast<std::size_t>(ar.get("agent.last_losses").count()));
}

PolicyFile Agent::policy_from(nn::Mlp& net, int take, const std::string& squash) const {
  PolicyFile p;
  p.algorithm = algorithm();
  p.normalize = norm_.enabled();
  p.norm_epsilon = norm_.epsilon();
  p.norm_clip = norm_.clip();
  p.obs_mean = norm_.stats().mean;
  p.obs_var = norm_.stats().var;
  p.net = net.def();
  p.tensors = nn::save_tensors(net.tensors("policy."));
  p.action_take = take;
  p.squash = squash;
  return p;
}

nn::Activation hidden_activation(const std::string& name) {
  if (name == "relu") return nn::Activation::kReLU;
  if (name == "tanh") return nn::Activation::kTanh;
  throw std::invalid_argument("activation must be relu or tanh (got '" + name + "')");
}

std::vector<nn::Index> to_sizes(const std::vector<std::int64_t>& v) { return {v.begin(), v.end()}; }

}  // namespace docksim::agents

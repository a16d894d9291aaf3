#include "docksim/agents/n_step.h"

#include <stdexcept>

#include <fmt/format.h>

#include "docksim/error.h"

namespace docksim::agents {

NStepWindows::NStepWindows(int n, double gamma, nn::Index obs_size, nn::Index action_size)
    : n_(n), gamma_(gamma), D_(obs_size), A_(action_size) {
  if (n < 2) throw std::invalid_argument("NStepWindows: n must be >= 2 (n = 1 is the agents' one-step path)");
}

NStepWindows::Window NStepWindows::fresh() const {
  Window w;
  w.obs = nn::Matrix::Zero(D_, n_);
  w.actions = nn::Matrix::Zero(A_, n_);
  w.rewards.assign(static_cast<std::size_t>(n_), 0.0);
  return w;
}

std::int64_t NStepWindows::add(const StepBatch& s, double reward_scale, ReplayBuffer& replay) {
  const nn::Index N = s.obs.cols();
  while (static_cast<nn::Index>(windows_.size()) < N) windows_.push_back(fresh());
  for (nn::Index i = 0; i < N; ++i) {
    Window& w = windows_[static_cast<std::size_t>(i)];
    const auto k = static_cast<std::size_t>(i);
    w.obs.col(w.count) = s.obs.col(i);
    w.actions.col(w.count) = s.actions.col(i);
    w.rewards[static_cast<std::size_t>(w.count)] = s.rewards[k] * reward_scale;
    ++w.count;
    const bool terminated = s.terminated[k] != 0, ended = terminated || s.truncated[k] != 0;
    if (ended)
      emit(w, w.count, s.final_obs.col(i).data(), terminated, replay);  // the episode's rest, each its own m
    else if (w.count == n_)
      emit(w, 1, s.final_obs.col(i).data(), false, replay);             // the oldest, m = n
  }
  return N;
}

void NStepWindows::emit(Window& w, int leave, const float* next_obs, bool terminated, ReplayBuffer& replay) const {
  const auto D = static_cast<std::size_t>(D_), A = static_cast<std::size_t>(A_);
  for (int k = 0; k < leave; ++k) {
    double ret = 0.0, discount = 1.0;
    for (int j = w.count - 1; j >= k; --j) ret = w.rewards[static_cast<std::size_t>(j)] + gamma_ * ret;
    for (int j = k; j < w.count; ++j) discount *= gamma_;
    replay.add({w.obs.col(k).data(), D}, {w.actions.col(k).data(), A}, ret, {next_obs, D}, terminated, discount);
  }
  const int keep = w.count - leave;
  for (int j = 0; j < keep; ++j) {
    w.obs.col(j) = w.obs.col(j + leave);
    w.actions.col(j) = w.actions.col(j + leave);
    w.rewards[static_cast<std::size_t>(j)] = w.rewards[static_cast<std::size_t>(j + leave)];
  }
  w.count = keep;
}

std::int64_t NStepWindows::pending() const {
  std::int64_t p = 0;
  for (const Window& w : windows_) p += w.count;
  return p;
}

void NStepWindows::save(Archive& ar, const std::string& prefix) const {
  std::vector<int> counts;
  std::vector<double> rewards;
  nn::Matrix obs(D_, pending()), actions(A_, pending());
  nn::Index c = 0;
  for (const Window& w : windows_) {
    counts.push_back(w.count);
    for (int j = 0; j < w.count; ++j, ++c) {
      obs.col(c) = w.obs.col(j);
      actions.col(c) = w.actions.col(j);
      rewards.push_back(w.rewards[static_cast<std::size_t>(j)]);
    }
  }
  ar.put_matrix(prefix + "obs", obs);
  ar.put_matrix(prefix + "actions", actions);
  ar.put_f64(prefix + "rewards", rewards);
  ar.meta[prefix + "counts"] = counts;
  ar.meta[prefix + "n"] = n_;
}

void NStepWindows::load(const Archive& ar, const std::string& prefix) {
  if (!ar.meta.contains(prefix + "counts") || ar.meta.at(prefix + "n").get<int>() != n_)
    throw LoadError({ar.file(), 0, 0}, prefix + "n",
                    fmt::format("the checkpoint has no n-step windows of n = {} (was it trained with another n_step?)", n_));
  const auto counts = ar.meta.at(prefix + "counts").get<std::vector<int>>();
  std::int64_t total = 0;
  for (int c : counts) {
    if (c < 0 || c >= n_) throw LoadError({ar.file(), 0, 0}, prefix + "counts", "a window count outside [0, n)");
    total += c;
  }
  const nn::Matrix obs = ar.get_matrix(prefix + "obs"), actions = ar.get_matrix(prefix + "actions");
  const std::vector<double> rewards = ar.get_f64(prefix + "rewards", static_cast<std::size_t>(total));
  if (obs.rows() != D_ || actions.rows() != A_ || obs.cols() != total || actions.cols() != total)
    throw LoadError({ar.file(), 0, 0}, prefix + "obs", "n-step windows do not match the recorded counts");
  windows_.clear();
  nn::Index c = 0;
  for (int count : counts) {
    Window w = fresh();
    for (int j = 0; j < count; ++j, ++c) {
      w.obs.col(j) = obs.col(c);
      w.actions.col(j) = actions.col(c);
      w.rewards[static_cast<std::size_t>(j)] = rewards[static_cast<std::size_t>(c)];
    }
    w.count = count;
    windows_.push_back(std::move(w));
  }
}

}  // namespace docksim::agents

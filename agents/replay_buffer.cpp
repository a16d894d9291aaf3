#include "docksim/agents/replay_buffer.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/error.h"

namespace docksim::agents {

ReplayBuffer::ReplayBuffer(std::int64_t capacity, nn::Index obs_size, nn::Index action_size, bool discounts)
    : capacity_(capacity), with_discounts_(discounts), obs_(obs_size, 0), actions_(action_size, 0), next_obs_(obs_size, 0) {
  if (capacity < 1) throw std::invalid_argument("replay buffer capacity must be >= 1");
}

void ReplayBuffer::grow(std::int64_t n) {
  // Storage doubles up to the capacity, so a 1e6 buffer in a 1e4-step run stays small.
  const nn::Index cols = std::min<nn::Index>(capacity_, std::max<nn::Index>(n, 2 * obs_.cols()));
  obs_.conservativeResize(Eigen::NoChange, cols);
  next_obs_.conservativeResize(Eigen::NoChange, cols);
  actions_.conservativeResize(Eigen::NoChange, cols);
  rewards_.conservativeResize(cols);
  dones_.conservativeResize(cols);
  if (with_discounts_) discounts_.conservativeResize(cols);
}

std::int64_t ReplayBuffer::add(const StepBatch& s, double reward_scale) {
  const auto D = static_cast<std::size_t>(s.obs.rows()), A = static_cast<std::size_t>(s.actions.rows());
  for (nn::Index i = 0; i < s.obs.cols(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    add({s.obs.col(i).data(), D}, {s.actions.col(i).data(), A}, s.rewards[k] * reward_scale,
        {s.final_obs.col(i).data(), D}, s.terminated[k] != 0);
  }
  return s.obs.cols();
}

void ReplayBuffer::add(std::span<const float> obs, std::span<const float> action, double reward,
                       std::span<const float> next_obs, bool terminated) {
  if (with_discounts_) throw std::logic_error("ReplayBuffer: a buffer with discounts takes transitions with their discount");
  put(obs, action, reward, next_obs, terminated);
}

void ReplayBuffer::add(std::span<const float> obs, std::span<const float> action, double reward,
                       std::span<const float> next_obs, bool terminated, double discount) {
  if (!with_discounts_) throw std::logic_error("ReplayBuffer: this buffer stores no discounts");
  if (pos_ >= obs_.cols()) grow(pos_ + 1);
  discounts_(pos_) = static_cast<float>(discount);
  put(obs, action, reward, next_obs, terminated);
}

void ReplayBuffer::put(std::span<const float> obs, std::span<const float> action, double reward,
                       std::span<const float> next_obs, bool terminated) {
  if (pos_ >= obs_.cols()) grow(pos_ + 1);
  obs_.col(pos_) = nn::ConstVecMap<float>(obs.data(), obs_.rows());
  next_obs_.col(pos_) = nn::ConstVecMap<float>(next_obs.data(), obs_.rows());
  actions_.col(pos_) = nn::ConstVecMap<float>(action.data(), actions_.rows());
  rewards_(pos_) = static_cast<float>(reward);
  dones_(pos_) = terminated ? 1.0f : 0.0f;
  pos_ = (pos_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

void ReplayBuffer::sample(nn::Index batch, nn::Rng& rng, ReplayBatch& out) const {
  out.obs.resize(obs_.rows(), batch);
  out.next_obs.resize(obs_.rows(), batch);
  out.actions.resize(actions_.rows(), batch);
  out.rewards.resize(batch);
  out.dones.resize(batch);
  if (with_discounts_) out.discounts.resize(batch);
  for (nn::Index j = 0; j < batch; ++j) {
    const auto k = std::min<nn::Index>(static_cast<nn::Index>(nn::uniform01(rng) * static_cast<double>(size_)), size_ - 1);
    out.obs.col(j) = obs_.col(k);
    out.next_obs.col(j) = next_obs_.col(k);
    out.actions.col(j) = actions_.col(k);
    out.rewards(j) = rewards_(k);
    out.dones(j) = dones_(k);
    if (with_discounts_) out.discounts(j) = discounts_(k);
  }
}

void ReplayBuffer::save(Archive& ar, const std::string& prefix) const {
  ar.put_matrix(prefix + "obs", obs_.leftCols(size_));
  ar.put_matrix(prefix + "next_obs", next_obs_.leftCols(size_));
  ar.put_matrix(prefix + "actions", actions_.leftCols(size_));
  ar.put_matrix(prefix + "rewards", rewards_.leftCols(size_));
  ar.put_matrix(prefix + "dones", dones_.leftCols(size_));
  if (with_discounts_) ar.put_matrix(prefix + "discounts", discounts_.leftCols(size_));
  ar.meta["replay"] = {{"size", size_}, {"pos", pos_}, {"capacity", capacity_}};
}

void ReplayBuffer::load(const Archive& ar, const std::string& prefix) {
  const auto& m = ar.meta.at("replay");
  if (m.at("capacity").get<std::int64_t>() != capacity_)
    throw LoadError({ar.file(), 0, 0}, "replay.capacity",
                    fmt::format("differs from the configuration (got {}, expected {})", m.at("capacity").get<std::int64_t>(), capacity_));
  size_ = m.at("size").get<std::int64_t>();
  pos_ = m.at("pos").get<std::int64_t>();
  obs_ = ar.get_matrix(prefix + "obs");
  next_obs_ = ar.get_matrix(prefix + "next_obs");
  actions_ = ar.get_matrix(prefix + "actions");
  rewards_ = ar.get_matrix(prefix + "rewards");
  dones_ = ar.get_matrix(prefix + "dones");
  if (with_discounts_) {
    if (!ar.has(prefix + "discounts"))
      throw LoadError({ar.file(), 0, 0}, prefix + "discounts", "missing: the checkpoint was trained without n-step returns");
    discounts_ = ar.get_matrix(prefix + "discounts");
    if (discounts_.cols() != size_) throw LoadError({ar.file(), 0, 0}, prefix + "discounts", "does not match the recorded size");
  }
  if (obs_.cols() != size_ || actions_.cols() != size_ || rewards_.cols() != size_)
    throw LoadError({ar.file(), 0, 0}, prefix + "obs", "replay arrays do not match the recorded size");
}

}  // namespace docksim::agents

// docksim Python extension — N docking environments stepped together in C++ threads
// (docksim._docksim.VecEnv, on docksim::VecEnv). The GIL is released for the whole batch; the
// observations go straight from each environment into one (N, obs_size) float32 array.
// Infos are Gymnasium 1.x vector infos: a dict of arrays, each key with a boolean mask "_key".
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "bindings.h"
#include "convert.h"
#include "docksim/vec_env.h"

namespace docksim::python {

namespace {

// The Python strings of the info keys ("key", "_key"), the reasons and numpy.empty, made once
// per vector env: making them again at every step would cost more than the step's numbers.
class Names {
 public:
  Names() : empty_(py::module_::import("numpy").attr("empty")) {}
  const std::pair<py::str, py::str>& key(const char* k) {
    auto it = keys_.find(k);
    if (it == keys_.end()) it = keys_.emplace(k, std::make_pair(py::str(k), py::str(std::string("_") + k))).first;
    return it->second;
  }
  const py::str& text(const char* s) {
    auto it = texts_.find(s);
    if (it == texts_.end()) it = texts_.emplace(s, py::str(s)).first;
    return it->second;
  }
  py::object object_array(py::ssize_t n) const { return empty_(n, "object"); }  // n Nones

 private:
  py::object empty_;
  std::unordered_map<std::string, std::pair<py::str, py::str>> keys_;
  std::unordered_map<std::string, py::str> texts_;
};

// One info per environment, or nullptr where an environment has none (SAME_STEP final_info).
using InfoColumn = std::vector<const StepInfo*>;

// Masks that are all True (a key every environment has: nearly all of them) share one read-only
// array per call, so a batch costs one numpy allocation per key, not two.
class InfoBatch {
 public:
  InfoBatch(const InfoColumn& infos, Names& names)
      : infos_(infos), names_(names), n_(static_cast<py::ssize_t>(infos.size())) {
    all_present_ = true;
    for (const StepInfo* i : infos_) all_present_ = all_present_ && i != nullptr;
    if (all_present_) {
      all_ = py::array_t<bool>(n_);
      std::fill_n(all_.mutable_data(), n_, true);
      all_.attr("flags").attr("writeable") = false;
    }
  }

  // d[key] = get(info) where the info exists and has the value (has(info)), else 0; d["_key"]
  // says where.
  template <class T, class Get, class Has>
  void put(py::dict& d, const char* key, Get get, Has has) const {
    py::array_t<T> values(n_);
    T* v = values.mutable_data();
    bool all = true;
    for (py::ssize_t i = 0; i < n_; ++i) {
      const StepInfo* info = infos_[static_cast<std::size_t>(i)];
      const bool present = info != nullptr && has(*info);
      all = all && present;
      v[i] = present ? static_cast<T>(get(*info)) : T{};
    }
    const auto& [name, mask_name] = names_.key(key);
    d[name] = values;
    d[mask_name] = all ? py::object(all_) : masked(has);
  }
  template <class T, class Get>
  void put(py::dict& d, const char* key, Get get) const {
    put<T>(d, key, get, [](const StepInfo&) { return true; });
  }
  // A nested dict and its mask (where the info exists).
  void put_dict(py::dict& d, const char* key, const py::dict& sub) const {
    const auto& [name, mask_name] = names_.key(key);
    d[name] = sub;
    d[mask_name] =
        all_present_ ? py::object(all_) : masked([](const StepInfo&) { return true; });
  }

  // A new mask: where the info exists and has(info).
  template <class Has>
  py::object masked(Has has) const {
    py::array_t<bool> mask(n_);
    for (py::ssize_t i = 0; i < n_; ++i) {
      const StepInfo* info = infos_[static_cast<std::size_t>(i)];
      mask.mutable_data()[i] = info != nullptr && has(*info);
    }
    return mask;
  }

  py::dict build() const {
    py::dict d;
    if (n_ == 0) return d;
    const StepInfo* any = nullptr;
    for (const StepInfo* i : infos_) any = any ? any : i;
    if (!any) return d;
    put<bool>(d, "success", [](const StepInfo& i) { return i.success; });
    {
      py::object values = names_.object_array(n_);
      for (py::ssize_t k = 0; k < n_; ++k) {
        const StepInfo* info = infos_[static_cast<std::size_t>(k)];
        const char* r = info ? to_string(info->reason) : nullptr;
        values[py::int_(k)] = info ? py::object(names_.text(*r ? r : "none")) : py::object(py::none());
      }
      d["reason"] = values;
      d["_reason"] = all_present_ ? py::object(all_) : masked([](const StepInfo&) { return true; });
    }
    put<std::int64_t>(d, "steps", [](const StepInfo& i) { return i.steps; });
    put<double>(d, "distance", [](const StepInfo& i) { return i.distance; });
    put<bool>(d, "inside_region", [](const StepInfo& i) { return i.inside_region; });
    put<bool>(d, "inside_capture", [](const StepInfo& i) { return i.inside_capture; });
    put<std::int64_t>(d, "held_steps", [](const StepInfo& i) { return i.held_steps; });
    put<double>(d, "arrival_speed", [](const StepInfo& i) { return i.arrival_speed; },
                [](const StepInfo& i) { return std::isfinite(i.arrival_speed) && i.held_steps > 0; });
    put<double>(d, "thrust_impulse", [](const StepInfo& i) { return i.thrust_impulse; });
    put<double>(d, "thrust_energy", [](const StepInfo& i) { return i.thrust_energy; });

    py::dict contact;
    put<std::int64_t>(contact, "onsets", [](const StepInfo& i) { return i.contact.onsets; });
    put<double>(contact, "time_s", [](const StepInfo& i) { return i.contact.time_s; });
    put<double>(contact, "max_impulse", [](const StepInfo& i) { return i.contact.max_impulse; });
    put<double>(contact, "first_speed", [](const StepInfo& i) { return i.contact.first_speed; },
                [](const StepInfo& i) { return std::isfinite(i.contact.first_speed); });
    py::dict zones;
    for (int z = 0; z < kContactZones; ++z)
      put<std::int64_t>(zones, to_string(static_cast<ContactZone>(z)),
                        [z](const StepInfo& i) { return i.contact.by_zone[static_cast<std::size_t>(z)]; });
    put_dict(contact, "by_zone", zones);
    put_dict(d, "contact", contact);

    py::dict terms;
    for (std::size_t t = 0; t < any->reward_terms.size(); ++t)
      put<double>(terms, any->reward_terms[t].name.c_str(), [t](const StepInfo& i) { return i.reward_terms[t].value; });
    put_dict(d, "reward_terms", terms);
    return d;
  }

 private:
  const InfoColumn& infos_;
  Names& names_;
  py::ssize_t n_;
  bool all_present_ = true;
  py::array_t<bool> all_;  // n_ x True, read-only (when all_present_)
};

AutoresetMode autoreset_mode(const std::string& name) {
  if (name == "next_step") return AutoresetMode::kNextStep;
  if (name == "same_step") return AutoresetMode::kSameStep;
  throw py::value_error(fmt::format("docksim: unknown autoreset mode '{}' (expected next_step or same_step)", name));
}

class VecCore {
 public:
  VecCore(const std::string& scenario, const OverridePairs& overrides, int num_envs, int threads,
          const std::string& autoreset, bool copy)
      : scenario_(std::make_shared<const ScenarioDef>(load_scenario(scenario, to_overrides(overrides)))),
        vec_(scenario_, num_envs, threads, autoreset_mode(autoreset)), copy_(copy) {}

  py::tuple reset(std::optional<std::uint64_t> seed) {
    Busy busy(mu_);
    py::array_t<float> obs = observations();
    float* o = obs.mutable_data();
    const std::vector<VecStep>* out = nullptr;
    {
      py::gil_scoped_release unlocked;
      out = seed ? &vec_.reset(*seed) : &vec_.reset();
      copy_obs(*out, o);
    }
    InfoColumn infos;
    for (const auto& s : *out) infos.push_back(&s.result.info);
    return py::make_tuple(obs, InfoBatch(infos, names_).build());
  }

  py::tuple step(py::handle actions) {
    Busy busy(mu_);
    read_actions(actions, vec_.size(), vec_.action_space(), actions_);
    const auto n = static_cast<py::ssize_t>(vec_.size());
    py::array_t<float> obs = observations();
    py::array_t<double> rewards(n);
    py::array_t<bool> terminated(n), truncated(n);
    float* o = obs.mutable_data();
    double* r = rewards.mutable_data();
    bool* te = terminated.mutable_data();
    bool* tr = truncated.mutable_data();
    const std::vector<VecStep>* out = nullptr;
    {
      py::gil_scoped_release unlocked;
      out = &vec_.step(actions_);
      copy_obs(*out, o);
      for (py::ssize_t i = 0; i < n; ++i) {
        const StepResult& s = (*out)[static_cast<std::size_t>(i)].result;
        r[i] = s.reward;
        te[i] = s.terminated;
        tr[i] = s.truncated;
      }
    }
    InfoColumn infos;
    for (const auto& s : *out) infos.push_back(&s.result.info);
    py::dict info = InfoBatch(infos, names_).build();
    if (vec_.autoreset_mode() == AutoresetMode::kSameStep) add_final(*out, info);
    return py::make_tuple(obs, rewards, terminated, truncated, info);
  }

  const VecEnv& vec() const { return vec_; }
  const ScenarioDef& scenario() const { return *scenario_; }

 private:
  // A new array per call (copy=True), else the same one, overwritten by every call.
  py::array_t<float> observations() {
    const auto shape = std::vector<py::ssize_t>{vec_.size(), static_cast<py::ssize_t>(vec_.observation_space().size())};
    if (copy_) return py::array_t<float>(shape);
    if (!buffer_) buffer_ = py::array_t<float>(shape);
    return *buffer_;
  }

  void copy_obs(const std::vector<VecStep>& out, float* o) const {
    const std::size_t d = vec_.observation_space().size();
    for (std::size_t i = 0; i < out.size(); ++i) std::copy_n(out[i].result.obs.data(), d, o + i * d);
  }

  // SAME_STEP: final_obs (object array, the finished episode's last observation) and
  // final_info (a vector info over the environments that finished), with their masks.
  void add_final(const std::vector<VecStep>& out, py::dict& info) {
    bool any = false;
    for (const auto& s : out) any = any || s.has_final;
    if (!any) return;
    const auto n = static_cast<py::ssize_t>(out.size());
    py::object final_obs = names_.object_array(n);
    py::array_t<bool> mask(n), info_mask(n);
    InfoColumn finals;
    for (py::ssize_t i = 0; i < n; ++i) {
      const VecStep& s = out[static_cast<std::size_t>(i)];
      mask.mutable_data()[i] = info_mask.mutable_data()[i] = s.has_final;
      final_obs[py::int_(i)] = s.has_final ? py::object(float_array(s.final_obs)) : py::none();
      finals.push_back(s.has_final ? &s.final_info : nullptr);
    }
    info["final_obs"] = final_obs;
    info["_final_obs"] = mask;
    info["final_info"] = InfoBatch(finals, names_).build();
    info["_final_info"] = info_mask;
  }

  std::shared_ptr<const ScenarioDef> scenario_;
  VecEnv vec_;
  bool copy_ = true;
  std::optional<py::array_t<float>> buffer_;
  std::vector<std::vector<double>> actions_;
  Names names_;
  std::mutex mu_;
};

}  // namespace

void bind_vec(py::module_& m) {
  py::class_<VecCore>(m, "VecEnv", "N docking environments stepped in C++ threads; use docksim.make_vec().")
      .def(py::init<const std::string&, const OverridePairs&, int, int, const std::string&, bool>(),
           py::arg("scenario"), py::arg("overrides"), py::arg("num_envs"), py::arg("threads"),
           py::arg("autoreset") = "next_step", py::arg("copy") = true)
      .def("reset", &VecCore::reset, py::arg("seed") = py::none(),
           "(obs, infos); environment i is reset with seed + i, or continues its RNG without a seed")
      .def("step", &VecCore::step, py::arg("actions"), "(obs, rewards, terminated, truncated, infos)")
      .def_property_readonly("num_envs", [](const VecCore& v) { return v.vec().size(); })
      .def_property_readonly("threads", [](const VecCore& v) { return v.vec().num_threads(); })
      .def_property_readonly("observation_space", [](const VecCore& v) { return box_tuple(v.vec().observation_space()); })
      .def_property_readonly("action_space", [](const VecCore& v) { return box_tuple(v.vec().action_space()); })
      .def_property_readonly("scenario_file", [](const VecCore& v) { return v.scenario().file; })
      .def_property_readonly("control_step", [](const VecCore& v) { return v.scenario().sim.control_step; })
      .def_property_readonly("warnings", [](const VecCore& v) { return v.scenario().warnings; });
}

}  // namespace docksim::python

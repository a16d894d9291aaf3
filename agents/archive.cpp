#include "docksim/agents/archive.h"

#include <sstream>

#include <fmt/format.h>

#include "docksim/error.h"

namespace docksim::agents {

void Archive::put(NpyArray a) {
  auto it = index_.find(a.name);
  if (it != index_.end()) {
    arrays_[it->second] = std::move(a);
    return;
  }
  index_[a.name] = arrays_.size();
  arrays_.push_back(std::move(a));
}

const NpyArray& Archive::get(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw LoadError({file_, 0, 0}, name, "array missing");
  return arrays_[it->second];
}

void Archive::put_matrix(const std::string& name, const nn::Matrix& m) {
  put(NpyArray::f32(name, {m.rows(), m.cols()}, {m.data(), static_cast<std::size_t>(m.size())}, true));
}

nn::Matrix Archive::get_matrix(const std::string& name) const {
  const NpyArray& a = get(name);
  if (a.dtype != DType::kF32 || a.shape.size() != 2 || !a.fortran_order)
    throw LoadError({file_, 0, 0}, name, "expected a float32 matrix in Fortran order");
  const auto v = a.as_f32();
  return nn::ConstMatMap<float>(v.data(), a.shape[0], a.shape[1]);
}

void Archive::put_tensors(const std::vector<nn::TensorView<float>>& views) {
  for (const auto& t : views)
    put(NpyArray::f32(t.name, {t.rows, t.cols}, {t.data, static_cast<std::size_t>(t.rows * t.cols)}, true));
}

void Archive::get_tensors(const std::vector<nn::TensorView<float>>& views) const {
  for (const auto& t : views) {  // check everything before writing anything
    const NpyArray& a = get(t.name);
    if (a.dtype != DType::kF32 || a.shape.size() != 2)
      throw LoadError({file_, 0, 0}, t.name, fmt::format("expected a float32 matrix (got {} with {} dimensions)",
                                                         npy_descr(a.dtype), a.shape.size()));
    if (a.shape[0] != t.rows || a.shape[1] != t.cols)
      throw LoadError({file_, 0, 0}, t.name,
                      fmt::format("{} mismatch (got {}x{}, expected {}x{})", a.shape[0] != t.rows ? "rows" : "cols",
                                  a.shape[0], a.shape[1], t.rows, t.cols));
  }
  for (const auto& t : views) {
    const auto v = get(t.name).as_f32();
    std::copy(v.begin(), v.end(), t.data);
  }
}

void Archive::put_f64(const std::string& name, const std::vector<double>& v) {
  put(NpyArray::f64(name, {static_cast<std::int64_t>(v.size())}, v));
}

std::vector<double> Archive::get_f64(const std::string& name, std::size_t expected_size) const {
  const NpyArray& a = get(name);
  if (a.dtype != DType::kF64 || a.count() != static_cast<std::int64_t>(expected_size))
    throw LoadError({file_, 0, 0}, name, fmt::format("expected {} float64 values (got {} of {})", expected_size,
                                                     a.count(), npy_descr(a.dtype)));
  return a.as_f64();
}

namespace {
std::vector<NpyArray> with_meta(const nlohmann::json& meta, const std::vector<NpyArray>& arrays) {
  const std::string text = meta.dump();
  std::vector<NpyArray> all;
  all.push_back(NpyArray::u8("meta", {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}));
  all.insert(all.end(), arrays.begin(), arrays.end());
  return all;
}
}  // namespace

void Archive::save(const std::string& path) const { write_npz(path, with_meta(meta, arrays_)); }

std::vector<std::uint8_t> Archive::to_bytes() const { return npz_bytes(with_meta(meta, arrays_)); }

Archive Archive::load(const std::string& path) { return from_arrays(read_npz(path), path); }

Archive Archive::from_bytes(const std::vector<std::uint8_t>& bytes, const std::string& where) {
  return from_arrays(parse_npz(bytes, where), where);
}

Archive Archive::from_arrays(std::vector<NpyArray> arrays, const std::string& path) {
  Archive ar;
  ar.file_ = path;
  for (auto& a : arrays) {
    if (a.name == "meta") {
      const std::string text(a.bytes.begin(), a.bytes.end());
      try {
        ar.meta = nlohmann::json::parse(text);
      } catch (const nlohmann::json::exception& e) {
        throw LoadError({path, 0, 0}, "meta", fmt::format("invalid JSON ({})", e.what()));
      }
    } else {
      ar.put(std::move(a));
    }
  }
  return ar;
}

std::string rng_state(const nn::Rng& rng) {
  std::ostringstream s;
  s << rng;
  return s.str();
}

void set_rng_state(nn::Rng& rng, const std::string& state, const std::string& file) {
  std::istringstream s(state);
  s >> rng;
  if (s.fail()) throw LoadError({file, 0, 0}, "rng", "not a random-generator state");
}

}  // namespace docksim::agents

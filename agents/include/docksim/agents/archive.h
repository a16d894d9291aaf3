// docksim agents — a named bag of arrays plus a JSON document, stored as an uncompressed .npz
// (npz.h): what checkpoints are made of (and what a policy file is written with). The JSON
// goes in the uint8 array "meta" (numpy: json.loads(z["meta"].tobytes())). Doubles in the
// JSON round-trip exactly (17 significant digits); RNG states are strings (the standard's
// textual mt19937_64 state).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "docksim/agents/nn/random.h"
#include "docksim/agents/nn/tensor.h"
#include "docksim/agents/npz.h"

namespace docksim::agents {

class Archive {
 public:
  nlohmann::json meta = nlohmann::json::object();

  void put(NpyArray a);
  bool has(const std::string& name) const { return index_.count(name) > 0; }
  // Throws LoadError "file: array 'name' missing".
  const NpyArray& get(const std::string& name) const;

  // Float matrices / tensors, shape [rows, cols], Fortran order (Eigen's layout).
  void put_matrix(const std::string& name, const nn::Matrix& m);
  nn::Matrix get_matrix(const std::string& name) const;
  void put_tensors(const std::vector<nn::TensorView<float>>& views);
  // Copies into the views; the shapes must match exactly (LoadError naming tensor and dimension).
  void get_tensors(const std::vector<nn::TensorView<float>>& views) const;
  void put_f64(const std::string& name, const std::vector<double>& v);
  std::vector<double> get_f64(const std::string& name, std::size_t expected_size) const;

  void save(const std::string& path) const;   // atomic
  static Archive load(const std::string& path);
  // The same as the bytes of a .npz file (data-parallel checkpoints carry each rank's archive).
  std::vector<std::uint8_t> to_bytes() const;
  static Archive from_bytes(const std::vector<std::uint8_t>& bytes, const std::string& where);
  const std::string& file() const { return file_; }

 private:
  static Archive from_arrays(std::vector<NpyArray> arrays, const std::string& path);
  std::vector<NpyArray> arrays_;
  std::map<std::string, std::size_t> index_;
  std::string file_;
};

std::string rng_state(const nn::Rng& rng);
// Throws LoadError if the text is not an mt19937_64 state.
void set_rng_state(nn::Rng& rng, const std::string& state, const std::string& file = "");

}  // namespace docksim::agents

// docksim agents — uncompressed .npz files (a zip of .npy arrays), read and written here
// without numpy, so policy files and checkpoints open directly with np.load(path).
//
//   zip:  local header + .npy per array, central directory, end record; method 0 ("stored"),
//         CRC-32 checked on reading; no ZIP64 (each file < 4 GiB).
//   .npy: format 1.0, "\x93NUMPY" 1 0, header length (uint16 LE), the header dict
//         {'descr': '<f4', 'fortran_order': True, 'shape': (3, 4), } padded with spaces and a
//         newline to a multiple of 64 bytes, then the raw little-endian data.
// dtypes: '<f4' float32, '<f8' float64, '<i8' int64, '|u1' uint8. A matrix is written with
// fortran_order True, so the column-major Eigen data needs no transposition.
// Writing goes to a temporary file renamed into place (atomic on POSIX): a reader never sees a
// half-written file. Reading a missing, truncated or corrupt file throws docksim::LoadError.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace docksim::agents {

enum class DType { kF32, kF64, kI64, kU8 };

struct NpyArray {
  std::string name;                 // the key numpy shows (the entry is "<name>.npy")
  DType dtype = DType::kF32;
  std::vector<std::int64_t> shape;  // () for a scalar
  bool fortran_order = false;
  std::vector<std::uint8_t> bytes;  // count() * item size, little-endian

  std::int64_t count() const;
  static NpyArray f32(std::string name, std::vector<std::int64_t> shape, std::span<const float> data,
                      bool fortran_order = false);
  static NpyArray f64(std::string name, std::vector<std::int64_t> shape, std::span<const double> data);
  static NpyArray i64(std::string name, std::vector<std::int64_t> shape, std::span<const std::int64_t> data);
  static NpyArray u8(std::string name, std::span<const std::uint8_t> data);  // 1-D
  // The data as values (the dtype must match, else std::invalid_argument).
  std::vector<float> as_f32() const;
  std::vector<double> as_f64() const;
  std::vector<std::int64_t> as_i64() const;
};

const char* npy_descr(DType t);  // "<f4", ...

// Writes path atomically (temporary file + rename). Throws std::runtime_error on I/O failure.
void write_npz(const std::string& path, const std::vector<NpyArray>& arrays);
// Reads every array. Throws LoadError "path: problem" (not a zip, truncated, CRC mismatch,
// compressed entry, bad .npy header, unsupported dtype, duplicate names).
std::vector<NpyArray> read_npz(const std::string& path);
// The same in memory (the bytes of a .npz file; `where` names them in messages).
std::vector<std::uint8_t> npz_bytes(const std::vector<NpyArray>& arrays);
std::vector<NpyArray> parse_npz(const std::vector<std::uint8_t>& bytes, const std::string& where);

// The bytes of a whole file written atomically (temporary + rename): checkpoints use this too.
void write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace docksim::agents

#include "docksim/agents/npz.h"

#include <unistd.h>
#include <zlib.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/csv_io.h"
#include "docksim/error.h"

namespace docksim::agents {

namespace {

std::size_t item_size(DType t) { return t == DType::kU8 ? 1 : t == DType::kF32 ? 4 : 8; }

// ---- little-endian byte plumbing ------------------------------------------------------------
void put16(std::vector<std::uint8_t>& o, std::uint32_t v) {
  o.push_back(v & 0xff);
  o.push_back((v >> 8) & 0xff);
}
void put32(std::vector<std::uint8_t>& o, std::uint32_t v) {
  put16(o, v & 0xffff);
  put16(o, v >> 16);
}
std::uint32_t get16(const std::uint8_t* p) { return p[0] | (p[1] << 8); }
std::uint32_t get32(const std::uint8_t* p) { return get16(p) | (get16(p + 2) << 16); }

template <typename T>
NpyArray make(std::string name, DType t, std::vector<std::int64_t> shape, std::span<const T> data, bool fortran) {
  NpyArray a{std::move(name), t, std::move(shape), fortran, {}};
  if (a.count() != static_cast<std::int64_t>(data.size()))
    throw std::invalid_argument(fmt::format("npz array '{}': shape holds {} values, data has {}", a.name, a.count(),
                                            data.size()));
  a.bytes.resize(data.size() * sizeof(T));
  if (!data.empty()) std::memcpy(a.bytes.data(), data.data(), a.bytes.size());
  return a;
}

template <typename T>
std::vector<T> values(const NpyArray& a, DType want) {
  if (a.dtype != want)
    throw std::invalid_argument(fmt::format("npz array '{}' is {}, not {}", a.name, npy_descr(a.dtype), npy_descr(want)));
  std::vector<T> v(a.bytes.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), a.bytes.data(), a.bytes.size());
  return v;
}

// ---- .npy -----------------------------------------------------------------------------------
std::vector<std::uint8_t> npy_bytes(const NpyArray& a) {
  std::string shape = "(";
  for (std::size_t i = 0; i < a.shape.size(); ++i) shape += fmt::format("{}, ", a.shape[i]);
  if (a.shape.size() > 1) shape.resize(shape.size() - 2);
  if (a.shape.size() == 1) shape.resize(shape.size() - 1);
  shape += ")";
  std::string h = fmt::format("{{'descr': '{}', 'fortran_order': {}, 'shape': {}, }}", npy_descr(a.dtype),
                              a.fortran_order ? "True" : "False", shape);
  while ((10 + h.size() + 1) % 64 != 0) h += ' ';
  h += '\n';
  std::vector<std::uint8_t> out = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0};
  put16(out, static_cast<std::uint32_t>(h.size()));
  out.insert(out.end(), h.begin(), h.end());
  out.insert(out.end(), a.bytes.begin(), a.bytes.end());
  return out;
}

// Value of `'key': ` in a .npy header dict (up to the next top-level comma or brace).
std::string header_value(const std::string& h, const std::string& key, const std::string& where) {
  const auto k = h.find("'" + key + "'");
  if (k == std::string::npos) throw LoadError({where, 0, 0}, "", fmt::format(".npy header has no '{}'", key));
  auto p = h.find(':', k) + 1;
  while (p < h.size() && h[p] == ' ') ++p;
  const auto end = h[p] == '(' ? h.find(')', p) + 1 : h.find_first_of(",}", p);
  return h.substr(p, end - p);
}

NpyArray parse_npy(const std::string& name, const std::uint8_t* p, std::size_t n, const std::string& where) {
  if (n < 10 || std::memcmp(p, "\x93NUMPY", 6) != 0)
    throw LoadError({where, 0, 0}, name, "not a .npy array (bad magic)");
  const int major = p[6];
  const std::size_t hlen = major == 1 ? get16(p + 8) : get32(p + 8);
  const std::size_t start = major == 1 ? 10 : 12;
  if (major < 1 || major > 3 || start + hlen > n) throw LoadError({where, 0, 0}, name, "truncated .npy header");
  const std::string h(reinterpret_cast<const char*>(p + start), hlen);
  NpyArray a;
  a.name = name;
  const std::string descr = header_value(h, "descr", where + ": " + name);
  if (descr == "'<f4'") a.dtype = DType::kF32;
  else if (descr == "'<f8'") a.dtype = DType::kF64;
  else if (descr == "'<i8'") a.dtype = DType::kI64;
  else if (descr == "'|u1'" || descr == "'<u1'") a.dtype = DType::kU8;
  else throw LoadError({where, 0, 0}, name, fmt::format("unsupported dtype (got {}, expected '<f4', '<f8', '<i8' or '|u1')", descr));
  a.fortran_order = header_value(h, "fortran_order", where) == "True";
  const std::string shape = header_value(h, "shape", where);
  for (std::size_t i = 1; i < shape.size();) {
    if (!std::isdigit(static_cast<unsigned char>(shape[i]))) { ++i; continue; }
    std::size_t j = i;
    while (j < shape.size() && std::isdigit(static_cast<unsigned char>(shape[j]))) ++j;
    if (j - i > 12) throw LoadError({where, 0, 0}, name, fmt::format("implausible shape {}", shape));
    a.shape.push_back(std::stoll(shape.substr(i, j - i)));
    i = j;
  }
  std::int64_t total = 1;  // bounded before count() multiplies the sizes
  for (auto s : a.shape) {
    if (s > 0 && total > (std::int64_t{1} << 40) / s)
      throw LoadError({where, 0, 0}, name, fmt::format("implausible shape {}", shape));
    total *= s;
  }
  const std::size_t data = n - start - hlen;
  if (static_cast<std::size_t>(a.count()) * item_size(a.dtype) != data)
    throw LoadError({where, 0, 0}, name, fmt::format("data size mismatch (got {} bytes, expected {} for shape {})", data,
                                                     a.count() * static_cast<std::int64_t>(item_size(a.dtype)), shape));
  a.bytes.assign(p + start + hlen, p + n);
  return a;
}

}  // namespace

const char* npy_descr(DType t) {
  switch (t) {
    case DType::kF32: return "<f4";
    case DType::kF64: return "<f8";
    case DType::kI64: return "<i8";
    case DType::kU8: return "|u1";
  }
  return "?";
}

std::int64_t NpyArray::count() const {
  std::int64_t c = 1;
  for (auto s : shape) c *= s;
  return c;
}
NpyArray NpyArray::f32(std::string name, std::vector<std::int64_t> shape, std::span<const float> data, bool fortran) {
  return make<float>(std::move(name), DType::kF32, std::move(shape), data, fortran);
}
NpyArray NpyArray::f64(std::string name, std::vector<std::int64_t> shape, std::span<const double> data) {
  return make<double>(std::move(name), DType::kF64, std::move(shape), data, false);
}
NpyArray NpyArray::i64(std::string name, std::vector<std::int64_t> shape, std::span<const std::int64_t> data) {
  return make<std::int64_t>(std::move(name), DType::kI64, std::move(shape), data, false);
}
NpyArray NpyArray::u8(std::string name, std::span<const std::uint8_t> data) {
  return make<std::uint8_t>(std::move(name), DType::kU8, {static_cast<std::int64_t>(data.size())}, data, false);
}
std::vector<float> NpyArray::as_f32() const { return values<float>(*this, DType::kF32); }
std::vector<double> NpyArray::as_f64() const { return values<double>(*this, DType::kF64); }
std::vector<std::int64_t> NpyArray::as_i64() const { return values<std::int64_t>(*this, DType::kI64); }

void write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes) {
  AtomicFile f(path);  // a temporary unique to this writer, fsync, rename (docksim/csv_io.h)
  f.out().write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  f.commit();
}

// ---- zip, stored ----------------------------------------------------------------------------
std::vector<std::uint8_t> npz_bytes(const std::vector<NpyArray>& arrays) {
  std::vector<std::uint8_t> out, central;
  for (const auto& a : arrays) {
    const std::vector<std::uint8_t> data = npy_bytes(a);
    const std::string name = a.name + ".npy";
    if (data.size() >= 0xffffffffu || out.size() >= 0xffffffffu)
      throw std::runtime_error(fmt::format("array '{}' too large for a zip without ZIP64", a.name));
    const auto crc = static_cast<std::uint32_t>(::crc32(0L, data.data(), static_cast<uInt>(data.size())));
    const auto offset = static_cast<std::uint32_t>(out.size());
    const auto size = static_cast<std::uint32_t>(data.size());
    // Local file header: version 2.0, no flags, stored, 1980-01-01 00:00.
    put32(out, 0x04034b50); put16(out, 20); put16(out, 0); put16(out, 0); put16(out, 0); put16(out, 0x21);
    put32(out, crc); put32(out, size); put32(out, size); put16(out, static_cast<std::uint32_t>(name.size())); put16(out, 0);
    out.insert(out.end(), name.begin(), name.end());
    out.insert(out.end(), data.begin(), data.end());
    // Central directory record.
    put32(central, 0x02014b50); put16(central, 20); put16(central, 20); put16(central, 0); put16(central, 0);
    put16(central, 0); put16(central, 0x21); put32(central, crc); put32(central, size); put32(central, size);
    put16(central, static_cast<std::uint32_t>(name.size())); put16(central, 0); put16(central, 0); put16(central, 0);
    put16(central, 0); put32(central, 0); put32(central, offset);
    central.insert(central.end(), name.begin(), name.end());
  }
  const auto cd_offset = static_cast<std::uint32_t>(out.size());
  out.insert(out.end(), central.begin(), central.end());
  put32(out, 0x06054b50); put16(out, 0); put16(out, 0);
  put16(out, static_cast<std::uint32_t>(arrays.size())); put16(out, static_cast<std::uint32_t>(arrays.size()));
  put32(out, static_cast<std::uint32_t>(central.size())); put32(out, cd_offset); put16(out, 0);
  return out;
}

void write_npz(const std::string& path, const std::vector<NpyArray>& arrays) {
  write_file_atomic(path, npz_bytes(arrays));
}

std::vector<NpyArray> read_npz(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw LoadError({path, 0, 0}, "", "cannot open file");
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return parse_npz(b, path);
}

std::vector<NpyArray> parse_npz(const std::vector<std::uint8_t>& b, const std::string& path) {
  auto fail = [&](const std::string& what) { return LoadError({path, 0, 0}, "", what); };
  if (b.size() < 4 || get32(b.data()) != 0x04034b50) {
    if (b.size() >= 22 && get32(b.data()) == 0x06054b50) return {};  // an empty zip
    throw fail("not a zip/.npz file (no local file header at the start)");
  }
  // End of central directory: the last signature within the final 64 KiB + 22 bytes.
  std::size_t eocd = std::string::npos;
  for (std::size_t i = b.size() >= 22 ? b.size() - 22 : 0; i + 22 <= b.size(); --i) {
    if (get32(&b[i]) == 0x06054b50) { eocd = i; break; }
    if (i == 0 || b.size() - i > 65557) break;
  }
  if (eocd == std::string::npos) throw fail("truncated zip/.npz file (no end-of-central-directory record)");
  const std::size_t entries = get16(&b[eocd + 10]);
  std::size_t p = get32(&b[eocd + 16]);
  std::vector<NpyArray> arrays;
  std::set<std::string> names;
  for (std::size_t e = 0; e < entries; ++e) {
    if (p + 46 > b.size() || get32(&b[p]) != 0x02014b50) throw fail("corrupt zip central directory");
    const std::uint32_t method = get16(&b[p + 10]), crc = get32(&b[p + 16]), csize = get32(&b[p + 20]);
    const std::size_t nlen = get16(&b[p + 28]), xlen = get16(&b[p + 30]), clen = get16(&b[p + 32]);
    const std::size_t local = get32(&b[p + 42]);
    if (p + 46 + nlen > b.size()) throw fail("corrupt zip central directory");
    std::string name(reinterpret_cast<const char*>(&b[p + 46]), nlen);
    p += 46 + nlen + xlen + clen;
    if (method != 0)
      throw LoadError({path, 0, 0}, name, fmt::format("compressed zip entry (method {}; expected 0, stored: write it with np.savez, not np.savez_compressed)", method));
    if (local + 30 > b.size() || get32(&b[local]) != 0x04034b50) throw fail("corrupt zip local header of " + name);
    const std::size_t start = local + 30 + get16(&b[local + 26]) + get16(&b[local + 28]);
    if (start + csize > b.size()) throw fail(fmt::format("truncated file: entry '{}' needs {} bytes, {} left", name, csize,
                                                         b.size() > start ? b.size() - start : 0));
    if (static_cast<std::uint32_t>(::crc32(0L, &b[start], csize)) != crc)
      throw LoadError({path, 0, 0}, name, "CRC-32 mismatch (the file is corrupt)");
    if (name.size() > 4 && name.ends_with(".npy")) name.resize(name.size() - 4);
    if (!names.insert(name).second) throw LoadError({path, 0, 0}, name, "duplicate array");
    arrays.push_back(parse_npy(name, &b[start], csize, path));
  }
  return arrays;
}

}  // namespace docksim::agents

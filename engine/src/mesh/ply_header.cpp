// docksim — PLY header check (ply_header.h).
#include "ply_header.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <limits>
#include <string>
#include <vector>

namespace docksim {
namespace {

constexpr std::array<std::string_view, 16> kTypes = {
    "char", "uchar", "short", "ushort", "int", "uint", "float", "double",
    "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};

bool is_type(std::string_view t) { return std::find(kTypes.begin(), kTypes.end(), t) != kTypes.end(); }

// Bytes of one binary value of type t (kTypes: char uchar int8 uint8 1, short ushort int16 uint16
// 2, int uint float int32 uint32 float32 4, double float64 8).
std::uint64_t type_bytes(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

// A property: a scalar of `type`, or a list with a count of `count_type` and items of `type`.
struct Property {
  bool list = false;
  std::string count_type, type;
};

// An element as the header declares it: the least number of bytes it takes in the body.
struct ElementSize {
  std::string name;
  int line = 0;
  std::uint64_t count = 0;
  std::uint64_t min_bytes = 0;  // per element (ASCII: 2 per property; binary: scalars and list counts)
  std::vector<Property> properties;
};

// The largest list count a count type holds (assimp's readers take any count the text gives).
std::uint64_t type_max(std::string_view t) {
  if (t == "char" || t == "int8") return 127;
  if (t == "uchar" || t == "uint8") return 255;
  if (t == "short" || t == "int16") return 32767;
  if (t == "ushort" || t == "uint16") return 65535;
  if (t == "int" || t == "int32") return 2147483647;
  return 4294967295u;
}

// Walks the body as the header lays it out: every list's count within its type and within the
// file (assimp allocates a list's count before reading its items: a count token of 4.3e13 asked
// for 11 GB, tests/fuzz/regression/mesh/ply-list-count-beyond-the-file.bin). Returns the problem
// or "". `body`: the bytes after the header.
std::string body_problem(std::string_view body, bool ascii, bool big_endian, const std::vector<ElementSize>& elements) {
  std::size_t at = 0;
  auto next_token = [&]() -> std::string_view {
    while (at < body.size() && std::isspace(static_cast<unsigned char>(body[at]))) ++at;
    const std::size_t start = at;
    while (at < body.size() && !std::isspace(static_cast<unsigned char>(body[at]))) ++at;
    return body.substr(start, at - start);
  };
  auto read_uint = [&](std::string_view t, std::uint64_t& v) -> bool {  // binary count of type t
    const std::uint64_t n = type_bytes(t);
    if (body.size() - at < n) return false;
    v = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
      const auto byte = static_cast<unsigned char>(body[at + (big_endian ? i : n - 1 - i)]);
      v = (v << 8) | byte;
    }
    at += n;
    const bool is_signed = !(t[0] == 'u');
    if (is_signed && (v >> (8 * n - 1)) != 0) v = std::numeric_limits<std::uint64_t>::max();  // negative
    return true;
  };
  for (const ElementSize& e : elements)
    for (std::uint64_t k = 0; k < e.count; ++k)
      for (const Property& p : e.properties) {
        // (Built only for a message: this loop runs once per value of the file.)
        const auto where = [&] { return "PLY body: element '" + e.name + "' entry " + std::to_string(k); };
        std::uint64_t count = 1;
        if (p.list) {
          if (ascii) {
            const std::string_view tok = next_token();
            if (tok.empty()) return where() + ": the file ends (expected a list count)";
            const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), count);
            if (r.ec != std::errc() || r.ptr != tok.data() + tok.size())
              return where() + ": bad list count (got '" + std::string(tok.substr(0, 30)) + "', expected an integer >= 0)";
          } else if (!read_uint(p.count_type, count)) {
            return where() + ": the file ends (expected a list count)";
          }
          if (count > type_max(p.count_type))
            return where() + ": list count out of range (got " +
                   (count == std::numeric_limits<std::uint64_t>::max() ? std::string("a negative count") : std::to_string(count)) +
                   ", expected at most " + std::to_string(type_max(p.count_type)) + " for a " + p.count_type + " count)";
        }
        if (ascii) {
          for (std::uint64_t i = 0; i < count; ++i)
            if (next_token().empty()) return where() + ": the file ends before the values the header declares";
        } else {
          const std::uint64_t bytes = type_bytes(p.type);
          if (count > (body.size() - at) / bytes) return where() + ": the file ends before the values the header declares";
          at += count * bytes;
        }
      }
  return "";
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string shown(std::string_view line) {
  std::string s(line.substr(0, 60));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return "'" + s + (line.size() > 60 ? "...'" : "'");
}

}  // namespace

bool looks_like_ply(std::string_view head) {
  return head.size() >= 4 && head.substr(0, 3) == "ply" && (head[3] == '\n' || head[3] == '\r');
}

std::string ply_header_problem(std::string_view head, std::uintmax_t file_size) {
  int line_no = 0;
  std::size_t pos = 0;
  bool in_element = false, ascii = true, big_endian = false;
  std::vector<ElementSize> elements;
  auto problem = [&](const std::string& what) { return "PLY header line " + std::to_string(line_no) + ": " + what; };
  while (true) {
    if (pos >= head.size() || pos >= kMaxPlyHeaderBytes) {
      return "PLY header: no 'end_header' line in the first " +
             std::to_string(std::min(head.size(), kMaxPlyHeaderBytes)) + " bytes (expected a header of at most " +
             std::to_string(kMaxPlyHeaderBytes) + " bytes ending with 'end_header')";
    }
    std::size_t end = head.find('\n', pos);
    if (end == std::string_view::npos) end = head.size();
    std::string_view line = head.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    const std::vector<std::string_view> w = words(line);
    if (line_no == 1) {
      if (w.size() != 1 || w[0] != "ply") return problem("not a PLY file (got " + shown(line) + ", expected 'ply')");
      continue;
    }
    if (line_no == 2) {
      const bool ok = w.size() == 3 && w[0] == "format" &&
                      (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian") &&
                      w[2] == "1.0";
      if (!ok)
        return problem("bad format line (got " + shown(line) +
                       ", expected 'format ascii|binary_little_endian|binary_big_endian 1.0')");
      ascii = w[1] == "ascii";
      big_endian = w[1] == "binary_big_endian";
      continue;
    }
    if (w.empty()) return problem("empty line (expected a header keyword)");
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (w.size() != 1) return problem("text after end_header (got " + shown(line) + ")");
      // Every element fits in what follows the header (an ASCII file's last line may lack its
      // line end: one byte of slack).
      const std::uint64_t body = file_size > pos ? file_size - pos + (ascii ? 1 : 0) : (ascii ? 1 : 0);
      std::uint64_t used = 0;
      for (const ElementSize& e : elements) {
        const std::uint64_t each = std::max<std::uint64_t>(e.min_bytes, 1);  // a line, or a byte
        const std::uint64_t room = body - std::min(used, body);
        if (e.count > room / each) {
          line_no = e.line;
          return problem("element '" + e.name + "' declares " + std::to_string(e.count) + " entries, which take at least " +
                         std::to_string(each) + " bytes each, but the file has " + std::to_string(room) +
                         " bytes left for them (expected a count the file holds)");
        }
        used += e.count * each;
      }
      // The whole file at hand: its body walked as the header lays it out.
      if (head.size() >= file_size && pos <= head.size())
        return body_problem(head.substr(std::min(pos, head.size())), ascii, big_endian, elements);
      return "";
    }
    if (w[0] == "element") {
      std::uint64_t count = 0;
      // (An out-of-range count leaves `count` unset: from_chars's error must be checked too — a
      // count of 6e21 read as 0 let assimp allocate 26 GB, ply-element-count-overflow.bin.)
      const auto parsed = w.size() == 3 ? std::from_chars(w[2].data(), w[2].data() + w[2].size(), count)
                                        : std::from_chars_result{nullptr, std::errc::invalid_argument};
      const bool numeric = w.size() == 3 && !w[2].empty() && parsed.ec == std::errc() &&
                           parsed.ptr == w[2].data() + w[2].size();
      if (!numeric)
        return problem("bad element line (got " + shown(line) + ", expected 'element NAME COUNT', COUNT an integer >= 0)");
      in_element = true;
      elements.push_back({std::string(w[1]), line_no, count, 0});
      continue;
    }
    if (w[0] == "property") {
      if (!in_element) return problem("property before any element (got " + shown(line) + ")");
      const bool scalar = w.size() == 3 && is_type(w[1]);
      const bool list = w.size() == 5 && w[1] == "list" && is_type(w[2]) && is_type(w[3]);
      if (!scalar && !list)
        return problem("bad property line (got " + shown(line) +
                       ", expected 'property TYPE NAME' or 'property list TYPE TYPE NAME', TYPE one of char, uchar, "
                       "short, ushort, int, uint, float, double, int8 ... float64)");
      elements.back().min_bytes += ascii ? 2 : type_bytes(scalar ? w[1] : w[2]);
      elements.back().properties.push_back(scalar ? Property{false, "", std::string(w[1])}
                                                  : Property{true, std::string(w[2]), std::string(w[3])});
      continue;
    }
    return problem("unknown header keyword (got " + shown(line) +
                   ", expected comment, obj_info, element, property or end_header)");
  }
}

}  // namespace docksim

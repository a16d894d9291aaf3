// docksim — PLY header check (ply_header.h).
#include "ply_header.h"

#include <algorithm>
#include <array>
#include <charconv>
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

// An element as the header declares it: the least number of bytes it takes in the body.
struct ElementSize {
  std::string name;
  int line = 0;
  std::uint64_t count = 0;
  std::uint64_t min_bytes = 0;  // per element (ASCII: 2 per property; binary: scalars and list counts)
};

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
  bool in_element = false, ascii = true;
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
      return "";
    }
    if (w[0] == "element") {
      std::uint64_t count = 0;
      const bool numeric = w.size() == 3 && !w[2].empty() &&
                           std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ptr ==
                               w[2].data() + w[2].size();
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
      continue;
    }
    return problem("unknown header keyword (got " + shown(line) +
                   ", expected comment, obj_info, element, property or end_header)");
  }
}

}  // namespace docksim

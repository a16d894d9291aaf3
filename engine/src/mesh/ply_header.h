// docksim — a PLY file's header, checked before assimp sees the file. assimp 5.2's PLY reader
// loops forever on some malformed headers (an element without a numeric count, found by
// tests/fuzz/fuzz_mesh), so docksim reads the header itself first and refuses what the PLY format
// (Greg Turk, 1994) does not allow:
//   ply
//   format ascii|binary_little_endian|binary_big_endian 1.0
//   comment ... | obj_info ...
//   element NAME COUNT              COUNT a non-negative integer
//   property TYPE NAME              TYPE char uchar short ushort int uint float double,
//   property list TYPE TYPE NAME         int8 uint8 int16 uint16 int32 uint32 float32 float64
//   end_header                      within the first kMaxPlyHeaderBytes bytes
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace docksim {

inline constexpr std::size_t kMaxPlyHeaderBytes = 64u << 10;

// True when `head` (the file's first bytes) starts like a PLY file ("ply" and a line end).
bool looks_like_ply(std::string_view head);

// The header's first problem as "PLY header line N: problem (got X, expected Y)", or "" when the
// header is well formed. `head`: the file's first bytes (at least kMaxPlyHeaderBytes of them, or
// the whole file if it is shorter).
std::string ply_header_problem(std::string_view head);

}  // namespace docksim

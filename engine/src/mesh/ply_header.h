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
// and the element counts must fit in the file: every element takes at least a few bytes (ASCII:
// a character and a separator per property; binary: its scalar properties' sizes and each list's
// count), so a header that declares more than the rest of the file can hold is refused — assimp
// allocates what the header declares before it reads (a 322-byte file declaring 2.2e9 vertices
// made it ask for 9 GB, tests/fuzz/regression/mesh/ply-vertex-count-beyond-the-file.bin). With the
// whole file at hand the body is walked as the header lays it out: every list count within its
// count type (uchar: 255) and within the file (a count token of 4.3e13 made assimp ask for 11 GB,
// tests/fuzz/regression/mesh/ply-list-count-beyond-the-file.bin).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace docksim {

inline constexpr std::size_t kMaxPlyHeaderBytes = 64u << 10;

// True when `head` (the file's first bytes) starts like a PLY file ("ply" and a line end).
bool looks_like_ply(std::string_view head);

// The header's first problem as "PLY header line N: problem (got X, expected Y)", or "" when the
// header is well formed and its elements fit in the file. `head`: the file's first bytes (at
// least kMaxPlyHeaderBytes of them, or the whole file: then its body is checked too);
// `file_size`: the whole file's size in bytes.
std::string ply_header_problem(std::string_view head, std::uintmax_t file_size);

}  // namespace docksim

// docksim — the resource limits of every input reader, in one place (scenarios/README.md
// "Limits"). Each is far above any real input and low enough that a malformed or hostile file is
// refused in well under a second, with the limit named, instead of exhausting memory or time.
#pragma once

#include <cstdint>
#include <string>

#include "docksim/error.h"

namespace docksim {

inline constexpr std::uintmax_t kMaxYamlFileBytes = 16u << 20;   // scenario, vehicle, config, sweep files
inline constexpr std::uintmax_t kMaxCsvFileBytes = 256u << 20;   // actions and trajectory CSVs
inline constexpr std::uintmax_t kMaxMeshFileBytes = 256u << 20;  // station and map meshes
inline constexpr std::size_t kMaxMeshTriangles = 2000000;        // after import and triangulation
inline constexpr int kMaxSonarBeams = 4096;                       // per sensor

// "too large for a <what> (got X MiB, expected at most Y MiB, the limit)" if the file at path is
// larger than limit bytes, else "". A missing file passes (the reader's own "cannot open" error
// follows). check_file_size throws it as LoadError({path}).
std::string file_size_problem(const std::string& path, std::uintmax_t limit, const std::string& what);
void check_file_size(const std::string& path, std::uintmax_t limit, const std::string& what);

}  // namespace docksim

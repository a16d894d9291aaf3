// The occupancy map of a scenario, built once and shared (scenario.h: scenario_map).
#include <cstdint>
#include <cstring>
#include <mutex>
#include <utility>
#include <vector>

#include "docksim/scenario.h"

namespace docksim {

class MapCache {
 public:
  std::mutex mutex;
  std::vector<std::pair<std::uint64_t, OccupancyMap>> maps;  // content hash -> built map
};

std::shared_ptr<MapCache> make_map_cache() { return std::make_shared<MapCache>(); }

namespace {

// FNV-1a over every number that decides the map's voxels.
class Fingerprint {
 public:
  void add(double x) { bytes(&x, sizeof x); }
  void add(int x) { bytes(&x, sizeof x); }
  void add(const Eigen::Vector3d& v) { for (int i = 0; i < 3; ++i) add(v[i]); }
  void add(const TriangleMesh& m) {
    add(static_cast<int>(m.vertices.size()));
    for (const auto& v : m.vertices) add(v);
    for (const auto& t : m.triangles) for (int i = 0; i < 3; ++i) add(t[i]);
  }
  std::uint64_t value() const { return h_; }

 private:
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ b[i]) * 0x100000001b3ull;
  }
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::uint64_t fingerprint(const MapSceneDef& d) {
  Fingerprint f;
  f.add(d.resolution);
  f.add(d.bounds.min());
  f.add(d.bounds.max());
  f.add(static_cast<int>(d.meshes.size()));
  for (const auto& m : d.meshes) f.add(m);
  f.add(d.seabed_depth ? 1 : 0);
  if (d.seabed_depth) f.add(*d.seabed_depth);
  f.add(d.seabed_mesh ? 1 : 0);
  if (d.seabed_mesh) f.add(*d.seabed_mesh);
  f.add(static_cast<int>(d.boxes.size()));
  for (const auto& b : d.boxes) {
    f.add(b.center);
    f.add(b.half_extents);
    f.add(b.yaw);
  }
  f.add(static_cast<int>(d.cylinders.size()));
  for (const auto& c : d.cylinders) {
    f.add(c.center);
    f.add(c.radius);
    f.add(c.height);
  }
  return f.value();
}

}  // namespace

OccupancyMap scenario_map(const ScenarioDef& s) {
  if (!s.map_cache) return OccupancyMap(s.map_scene);
  const std::uint64_t key = fingerprint(s.map_scene);
  std::lock_guard<std::mutex> lock(s.map_cache->mutex);  // a second caller waits for the build
  for (const auto& [k, map] : s.map_cache->maps)
    if (k == key) return map;
  s.map_cache->maps.emplace_back(key, OccupancyMap(s.map_scene));
  return s.map_cache->maps.back().second;
}

}  // namespace docksim

// docksim — the pieces of the scenario loader (private to the engine).
#pragma once

#include <filesystem>

#include "docksim/scenario.h"
#include "io/yaml_reader.h"

namespace docksim {

// load_scenario() on a parsed file: root is the file's top-level map (scenario_yaml.cpp).
ScenarioDef read_scenario(const YamlNode& root, const std::string& path);

// An angle given as `key` [rad] or `key_deg` [deg] (not both); fallback if neither.
double read_angle(const YamlNode& parent, const std::string& key, double fallback);

// A `mesh:` map (file, units, scale, y_up, pose); the pose is as written (scenario_yaml.cpp).
MeshDef read_mesh_def(const YamlNode& n, const std::filesystem::path& dir);

// The `map:` section (absent: all defaults) into s.map_scene, s.obstacle_meshes_W,
// s.seabed_mesh_W and s.map_collisions; needs s.station_mesh_W loaded (map_yaml.cpp).
void read_map_section(ScenarioDef& s, const YamlNode& root, const std::filesystem::path& dir);

// Checks that need several sections at once (scenario_checks.cpp).
void check_scenario_geometry(ScenarioDef& s, const YamlNode& root);

// The success test against the station mesh: the capture volume is free space inside it, the
// hold time fits an episode; warnings for a paper box on a station with walls (capture_checks.cpp).
void check_success_test(ScenarioDef& s, const YamlNode& root);

// Obstacles as triangle meshes, world frame, outward wound: a box as 12 triangles, a cylinder as
// n >= 24 full-height facets and two fans. Few triangles on purpose: the physics world makes
// one static body per 0.3 m cell of triangle centroids, and Bullet updates every body's bounds
// every substep (map_geometry.cpp).
TriangleMesh box_mesh(const BoxObstacle& box);
TriangleMesh cylinder_mesh(const CylinderObstacle& cyl);

// The default map bounds: the workspace box (station frame to world; planar: the vehicle's
// depth) grown by margin on every side, then extended to hold the station mesh, every obstacle
// mesh and the flat seabed's voxel layer; a seabed mesh extends the z range only
// (map_geometry.cpp).
Eigen::AlignedBox3d default_map_bounds(const ScenarioDef& s, double margin);

}  // namespace docksim

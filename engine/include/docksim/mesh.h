// docksim — triangle meshes from files (station geometry, obstacles, seabed).
//
// load_mesh reads OBJ, STL (ASCII and binary), PLY, Collada (.dae), glTF 2 (.gltf, .glb) and the
// other formats assimp 5.2 reads, merges every mesh of the scene into one triangle soup in the
// world frame and checks it. assimp stays inside engine/src/mesh/mesh_loader.cpp.
//
// From file coordinates p_F to world coordinates p_W (NED), in this order:
//   1. node transforms of the file's scene graph (glTF/Collada/... hierarchies) are applied, and
//      Collada's <unit meter="..."> scale (assimp always applies it);
//   2. the Collada <up_axis> declaration is IGNORED: every format is read as the numbers written
//      in the file (assimp 5.2 by default rotates Z_UP and X_UP Collada files to Y-up; docksim
//      turns that off so the same geometry in OBJ and DAE loads identically);
//   3. y_up = true rotates the file frame F into the mesh frame M by
//        p_M = (x_F, z_F, -y_F),
//      i.e. file +Y (up) becomes mesh -z (up in NED), file +Z becomes mesh +y, x is unchanged
//      (a rotation of -90 deg about x), so a Y-up file (glTF always; many exporters) stands
//      upright. A Z-up authored file (Blender's own frame, most CAD, Z_UP Collada) needs
//      roll = pi instead. Both routes agree: a Blender model exported as Y-up glTF and loaded
//      with y_up, or exported Z-up and loaded with roll = pi, gives p_M = (x_B, -y_B, -z_B);
//   4. multiply by meters_per_unit(units) * scale;
//   5. p_W = position_W + R_WM p_M,  R_WM = Rz(yaw) Ry(pitch) Rx(roll)  (ZYX, as for vehicles).
//
// Vertices are welded by position: assimp joins the vertices of one mesh closer than 1e-5 file
// units (normals, texture coordinates and colours are discarded first, so they do not keep
// vertices apart), docksim joins bit-identical positions across meshes. Triangles of zero area
// are dropped (and counted), lines and points ignored. assimp stores coordinates as float32 and
// its text parsers are not correctly rounded: expect ~1e-7 relative error on the file's numbers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "docksim/error.h"
#include "docksim/types.h"

namespace docksim {

// How a scenario names a mesh. All fields are checked by load_mesh.
struct MeshDef {
  enum class Units { kM, kCm, kMm };  // unit of the numbers in the file

  std::string path;                 // mesh file; absolute (the scenario resolves relative paths)
  double scale = 1.0;               // [-] multiplies after unit conversion; finite, > 0
  Units units = Units::kM;          // file unit; Collada files carrying <unit> are already in m
  bool y_up = false;                // file authored Y-up: p_M = (x_F, z_F, -y_F), see above
  Vec3 position_W = Vec3::Zero();   // [m] origin of the mesh frame M in the world (NED)
  double roll = 0.0;                // [rad] ZYX Euler angles of M in the world
  double pitch = 0.0;               // [rad]
  double yaw = 0.0;                 // [rad]
  SourceLocation where;             // scenario file/line/col of the `mesh` key, for messages
  std::string key_path = "mesh";    // dotted key path of the mesh in the scenario ("station.mesh")
};

MeshDef default_mesh_def();

// Metres per file unit: kM 1, kCm 0.01, kMm 0.001.
double meters_per_unit(MeshDef::Units units);
// "m", "cm", "mm" (and back); nullopt for anything else.
const char* to_string(MeshDef::Units units);
std::optional<MeshDef::Units> mesh_units_from_string(std::string_view name);

// Indexed triangle mesh in the world frame, all transforms applied. Triangles index vertices
// (0-based) with the file's winding (counter-clockwise seen from the front, for most formats).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   // [m] world frame
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, every triangle of area > 0
  std::size_t dropped_degenerate = 0;      // zero-area triangles found in the file and dropped

  Eigen::AlignedBox3d bounds() const;      // [m] axis-aligned box of all vertices (empty if none)
  double area() const;                     // [m^2] total area of all triangles
};

// Loads, transforms, merges and checks a mesh. Throws LoadError (at def.where, key def.key_path,
// message naming the mesh file) if: scale or pose is not valid; the file does not exist, is not a
// regular file or cannot be opened; assimp cannot import it (its error string is quoted); the
// scene holds no meshes or no triangles; a vertex is not finite; the total area is zero.
TriangleMesh load_mesh(const MeshDef& def);

}  // namespace docksim

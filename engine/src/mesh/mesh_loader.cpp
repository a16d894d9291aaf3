// docksim — mesh loading through assimp. The only file of docksim that includes assimp headers.
#include "docksim/mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "docksim/input_limits.h"
#include "ply_header.h"

namespace docksim {
namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string format_double(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string format_vec(const Eigen::Vector3d& v) {
  return "(" + format_double(v.x()) + ", " + format_double(v.y()) + ", " + format_double(v.z()) + ")";
}

// Hash of the exact bits of a position; -0.0 and +0.0 are the same position.
struct ExactKey {
  std::uint64_t x, y, z;
  bool operator==(const ExactKey&) const = default;
};
struct ExactKeyHash {
  std::size_t operator()(const ExactKey& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= k.y + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= k.z + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};
ExactKey exact_key(const Eigen::Vector3d& p) {
  return {std::bit_cast<std::uint64_t>(p.x() + 0.0), std::bit_cast<std::uint64_t>(p.y() + 0.0),
          std::bit_cast<std::uint64_t>(p.z() + 0.0)};
}

// File frame F -> mesh frame M for y_up: p_M = (x_F, z_F, -y_F).
Eigen::Matrix3d R_MF(bool y_up) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (y_up) R << 1, 0, 0,  //
                 0, 0, 1,  //
                 0, -1, 0;
  return R;
}

// R_WM = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d R_WM(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double triangle_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

// ---- checks on the definition, before touching the file -------------------------------------
void check_def(const MeshDef& def) {
  if (!(std::isfinite(def.scale) && def.scale > 0.0)) {
    throw LoadError(def.where, def.key_path + ".scale",
                    "mesh scale must be positive and finite (got " + format_double(def.scale) +
                        ", expected > 0)");
  }
  if (!def.position_W.allFinite()) {
    throw LoadError(def.where, def.key_path + ".position",
                    "mesh position must be finite (got " + format_vec(def.position_W) + ")");
  }
  const std::pair<const char*, double> angles[] = {
      {"roll", def.roll}, {"pitch", def.pitch}, {"yaw", def.yaw}};
  for (const auto& [name, value] : angles) {
    if (!std::isfinite(value)) {
      throw LoadError(def.where, def.key_path + "." + name,
                      std::string("mesh ") + name + " must be finite (got " + format_double(value) + ")");
    }
  }
  if (def.path.empty()) {
    throw LoadError(def.where, def.key_path, "mesh file path is empty (expected a file name)");
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(def.path, ec);
  if (!fs::exists(status)) {
    throw LoadError(def.where, def.key_path, "mesh file " + quoted(def.path) + " does not exist");
  }
  if (!fs::is_regular_file(status)) {
    throw LoadError(def.where, def.key_path,
                    "mesh file " + quoted(def.path) + " is not a regular file");
  }
  if (!std::ifstream(def.path, std::ios::binary).good()) {
    throw LoadError(def.where, def.key_path,
                    "mesh file " + quoted(def.path) + " cannot be opened for reading");
  }
}

// A file named .ply, or one that starts like a PLY file (assimp also picks its reader by content),
// gets docksim's header check first (ply_header.h: assimp 5.2 hangs on some malformed headers).
template <class Fail>
void check_ply_header(const std::string& path, const Fail& fail, const std::string& file) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // assimp reports the file it cannot open
  std::string head(kMaxPlyHeaderBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".ply" && !looks_like_ply(head)) return;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > head.size()) {  // the whole file (at most kMaxMeshFileBytes, checked before): its body is walked too
    std::ostringstream all;
    all << std::ifstream(path, std::ios::binary).rdbuf();
    head = all.str();
  }
  if (const std::string why = ply_header_problem(head, ec ? head.size() : size); !why.empty()) throw fail(file + ": " + why);
}

}  // namespace

MeshDef default_mesh_def() { return MeshDef{}; }

double meters_per_unit(MeshDef::Units units) {
  switch (units) {
    case MeshDef::Units::kM: return 1.0;
    case MeshDef::Units::kCm: return 0.01;
    case MeshDef::Units::kMm: return 0.001;
  }
  invariant_failed("unknown MeshDef::Units", __FILE__, __LINE__);
}

const char* to_string(MeshDef::Units units) {
  switch (units) {
    case MeshDef::Units::kM: return "m";
    case MeshDef::Units::kCm: return "cm";
    case MeshDef::Units::kMm: return "mm";
  }
  invariant_failed("unknown MeshDef::Units", __FILE__, __LINE__);
}

std::optional<MeshDef::Units> mesh_units_from_string(std::string_view name) {
  if (name == "m") return MeshDef::Units::kM;
  if (name == "cm") return MeshDef::Units::kCm;
  if (name == "mm") return MeshDef::Units::kMm;
  return std::nullopt;
}

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;  // empty
  for (const Eigen::Vector3d& v : vertices) box.extend(v);
  return box;
}

double TriangleMesh::area() const {
  double total = 0.0;
  for (const Eigen::Vector3i& t : triangles) {
    total += triangle_area(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
  }
  return total;
}

TriangleMesh load_mesh(const MeshDef& def) {
  check_def(def);
  const std::string file = "mesh file " + quoted(def.path);
  auto fail = [&](const std::string& problem) { return LoadError(def.where, def.key_path, problem); };

  // ---- import: one scene, node transforms baked into the vertices ----------------------------
  // Normals, texture coordinates, colours etc. are removed first so that JoinIdenticalVertices
  // welds by position alone (STL carries a normal per facet, which would keep every facet apart).
  if (const std::string why = file_size_problem(def.path, kMaxMeshFileBytes, "mesh file"); !why.empty())
    throw fail(file + ": " + why);
  check_ply_header(def.path, fail, file);
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);  // no fake bone meshes
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS);
  const unsigned flags = aiProcess_RemoveComponent | aiProcess_Triangulate |
                         aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices;
  const aiScene* scene = importer.ReadFile(def.path, 0);
  if (scene == nullptr) {
    throw fail("cannot import " + file + ": " + importer.GetErrorString() +
               " (expected OBJ, STL, PLY, DAE, glTF/GLB or another format assimp reads)");
  }
  if (scene->mNumMeshes == 0) {
    throw fail(file + " contains no meshes (got an empty scene, expected triangles)");
  }
  std::size_t faces_in_file = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces_in_file += scene->mMeshes[m]->mNumFaces;
  if (faces_in_file == 0) {
    throw fail(file + " contains no faces (got " + std::to_string(scene->mNumMeshes) +
               " mesh(es) with vertices only, expected triangles)");
  }
  if (faces_in_file > kMaxMeshTriangles) {
    throw fail(file + " has too many faces (got " + std::to_string(faces_in_file) + ", expected at most " +
               std::to_string(kMaxMeshTriangles) + ", the limit)");
  }
  // assimp's post-processing trusts the importers' indices; some importers (PLY in assimp 5.2) pass
  // a file's out-of-range vertex index through, and triangulation then reads out of bounds (found
  // by tests/fuzz/fuzz_mesh). Checked here, before any post-processing step.
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      // A face without indices (a PLY face list cut short) trips an assertion, an abort, in
      // assimp's triangulation (tests/fuzz/regression/mesh/ply-face-without-indices.bin).
      if (face.mNumIndices == 0 || face.mIndices == nullptr)
        throw fail(file + ": face " + std::to_string(f) + " of mesh " + std::to_string(m) +
                   " has no vertex indices (expected 3 or more per face)");
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) {
          throw fail(file + ": face " + std::to_string(f) + " of mesh " + std::to_string(m) + " refers to vertex " +
                     std::to_string(face.mIndices[k]) + " (got an index out of range, expected < " +
                     std::to_string(mesh->mNumVertices) + ", the mesh's vertex count)");
        }
      }
    }
  }
  scene = importer.ApplyPostProcessing(flags);
  if (scene == nullptr) {
    throw fail("cannot process " + file + ": " + importer.GetErrorString());
  }

  // ---- merge all meshes, file frame -> world frame, weld by exact position --------------------
  const double s = meters_per_unit(def.units) * def.scale;
  const Eigen::Matrix3d A = s * R_WM(def.roll, def.pitch, def.yaw) * R_MF(def.y_up);
  TriangleMesh out;
  std::unordered_map<ExactKey, int, ExactKeyHash> index_of;
  std::size_t faces_seen = 0;
  std::vector<int> remap;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    remap.assign(mesh->mNumVertices, -1);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      ++faces_seen;
      Eigen::Vector3i tri;
      for (int c = 0; c < 3; ++c) {
        const unsigned i = face.mIndices[c];
        if (i >= mesh->mNumVertices) {
          throw fail(file + " has a face index out of range (got index " + std::to_string(i) +
                     " in mesh " + std::to_string(m) + ", expected < " +
                     std::to_string(mesh->mNumVertices) + ")");
        }
        if (remap[i] < 0) {
          const aiVector3D& p = mesh->mVertices[i];
          const Eigen::Vector3d p_F(p.x, p.y, p.z);
          const Eigen::Vector3d p_W = def.position_W + A * p_F;
          if (!p_F.allFinite() || !p_W.allFinite()) {
            throw fail(file + " has a non-finite vertex (got vertex " + std::to_string(i) +
                       " of mesh " + std::to_string(m) + " = " + format_vec(p_F) +
                       (p_F.allFinite() ? " in the file, " + format_vec(p_W) + " after scale and pose" : "") +
                       ", expected finite coordinates)");
          }
          const auto [it, inserted] = index_of.try_emplace(exact_key(p_W), int(out.vertices.size()));
          if (inserted) out.vertices.push_back(p_W);
          remap[i] = it->second;
        }
        tri[c] = remap[i];
      }
      if (triangle_area(out.vertices[tri[0]], out.vertices[tri[1]], out.vertices[tri[2]]) > 0.0) {
        out.triangles.push_back(tri);
      } else {
        ++out.dropped_degenerate;
      }
    }
  }

  // ---- checks on the result ---------------------------------------------------------------
  if (faces_seen == 0) {
    throw fail(file + " contains no triangles (got " + std::to_string(scene->mNumMeshes) +
               " mesh(es) with only points or lines, expected faces)");
  }
  if (out.triangles.empty()) {
    throw fail(file + " has zero total area (got " + std::to_string(faces_seen) +
               " triangle(s), all degenerate; expected area > 0)");
  }
  // Drop vertices only used by degenerate triangles, keeping first-use order.
  if (out.dropped_degenerate > 0) {
    std::vector<int> used(out.vertices.size(), -1);
    std::vector<Eigen::Vector3d> kept;
    for (Eigen::Vector3i& t : out.triangles) {
      for (int c = 0; c < 3; ++c) {
        if (used[t[c]] < 0) {
          used[t[c]] = int(kept.size());
          kept.push_back(out.vertices[t[c]]);
        }
        t[c] = used[t[c]];
      }
    }
    out.vertices = std::move(kept);
  }
  return out;
}

}  // namespace docksim

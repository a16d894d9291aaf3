// Mesh loading (every format, every transform, every error message) and the shipped station.
#include "docksim/mesh.h"

#include <gtest/gtest.h>


#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <utility>

#include <sys/wait.h>
#include <unistd.h>

namespace docksim {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
const std::string kData = DOCKSIM_SOURCE_DIR "/tests/mesh/data/";
const std::string kStations = DOCKSIM_SOURCE_DIR "/assets/stations/";

MeshDef def_for(const std::string& path) {
  MeshDef def = default_mesh_def();
  def.path = path;
  def.key_path = "station.mesh";
  def.where = {"scenario.yaml", 12, 3};
  return def;
}

void expect_bounds(const TriangleMesh& mesh, const Vector3d& lo, const Vector3d& hi, double tol) {
  const Eigen::AlignedBox3d b = mesh.bounds();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.min()[i], lo[i], tol) << "min axis " << i;
    EXPECT_NEAR(b.max()[i], hi[i], tol) << "max axis " << i;
  }
}

// Divergence theorem: positive when every triangle is wound with its normal pointing outward.
double signed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (const Eigen::Vector3i& t : m.triangles) {
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  }
  return v;
}

// Watertight and consistently wound: every directed edge once, and its reverse once.
bool closed_and_oriented(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> count;
  for (const Eigen::Vector3i& t : m.triangles) {
    for (int c = 0; c < 3; ++c) ++count[{t[c], t[(c + 1) % 3]}];
  }
  for (const auto& [edge, n] : count) {
    const auto reverse = count.find({edge.second, edge.first});
    if (n != 1 || reverse == count.end() || reverse->second != 1) return false;
  }
  return true;
}

// Number of triangles the segment p -> q crosses (Moller-Trumbore, edges excluded).
int segment_hits(const TriangleMesh& m, const Vector3d& p, const Vector3d& q) {
  const Vector3d d = q - p;
  int hits = 0;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Vector3d& a = m.vertices[t[0]];
    const Vector3d e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a;
    const Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-15) continue;
    const Vector3d s = p - a;
    const double u = s.dot(h) / det;
    const Vector3d qv = s.cross(e1);
    const double v = d.dot(qv) / det;
    const double l = e2.dot(qv) / det;
    if (u > 0 && v > 0 && u + v < 1 && l >= 0 && l <= 1) ++hits;
  }
  return hits;
}

// A scratch folder for the broken files of the error tests, written from raw strings.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("docksim_mesh_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& name, const std::string& content) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string error_of(const MeshDef& def) {
  try {
    load_mesh(def);
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 12);
    return e.what();
  }
  ADD_FAILURE() << "no LoadError for " << def.path;
  return "";
}

// ---- every format loads the same box -------------------------------------------------------
// make_test_meshes.py: x in [1, 2], y in [-0.5, 3], z in [0.25, 0.75]; area 11.5; volume 1.75.
const Vector3d kBoxLo(1.0, -0.5, 0.25), kBoxHi(2.0, 3.0, 0.75);

class EveryFormat : public ::testing::TestWithParam<std::pair<const char*, bool>> {};

TEST_P(EveryFormat, LoadsTheSameClosedBox) {
  MeshDef def = def_for(kData + GetParam().first);
  def.y_up = GetParam().second;
  const TriangleMesh m = load_mesh(def);
  EXPECT_EQ(m.triangles.size(), 12u);  // quads triangulated
  EXPECT_EQ(m.vertices.size(), 8u);    // welded by position, across meshes too
  EXPECT_EQ(m.dropped_degenerate, 0u);
  expect_bounds(m, kBoxLo, kBoxHi, 1e-15);
  EXPECT_DOUBLE_EQ(m.area(), 11.5);
  EXPECT_NEAR(signed_volume(m), 1.75, 1e-12);  // winding kept (normals outward)
  EXPECT_TRUE(closed_and_oriented(m));
}

INSTANTIATE_TEST_SUITE_P(
    Mesh, EveryFormat,
    ::testing::Values(std::pair{"box.obj", false}, std::pair{"box_two_objects.obj", false},
                      std::pair{"box_ascii.stl", false}, std::pair{"box_binary.stl", false},
                      std::pair{"box.ply", false},
                      // Collada: node <translate> applied; Z_UP ignored (assimp would rotate it)
                      std::pair{"box_zup.dae", false},
                      // Collada: <unit meter="0.01"> applied by assimp, Y_UP ignored
                      std::pair{"box_cm.dae", false},
                      // glTF: parent scale 2 and child translation applied; authored Y-up
                      std::pair{"box_yup.gltf", true}, std::pair{"box_yup.glb", true}),
    [](const auto& info) {
      std::string name = info.param.first;
      for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(Mesh, GltfWithoutYUpKeepsTheFileCoordinates) {
  for (const char* name : {"box_yup.gltf", "box_yup.glb"}) {
    const TriangleMesh m = load_mesh(def_for(kData + name));
    // file (x, y, z) = world box (x, -z, y); y_up maps it back with (x, z, -y).
    expect_bounds(m, {1.0, -0.75, -0.5}, {2.0, -0.25, 3.0}, 1e-15);
  }
}

// ---- transforms, against hand-computed bounds (box.obj) --------------------------------------
struct TransformCase {
  const char* name;
  MeshDef::Units units;
  double scale;
  bool y_up;
  Vector3d position;
  double roll, pitch, yaw;
  Vector3d lo, hi;
  double area;
};

void PrintTo(const TransformCase& c, std::ostream* os) { *os << c.name; }

class Transforms : public ::testing::TestWithParam<TransformCase> {};

TEST_P(Transforms, MoveTheBoundsAsComputedByHand) {
  const TransformCase& c = GetParam();
  MeshDef def = def_for(kData + "box.obj");
  def.units = c.units;
  def.scale = c.scale;
  def.y_up = c.y_up;
  def.position_W = c.position;
  def.roll = c.roll;
  def.pitch = c.pitch;
  def.yaw = c.yaw;
  const TriangleMesh m = load_mesh(def);
  expect_bounds(m, c.lo, c.hi, 1e-12);
  EXPECT_NEAR(m.area(), c.area, 1e-12 * c.area);
  EXPECT_GT(signed_volume(m), 0.0);  // proper rotations never mirror
}

using U = MeshDef::Units;
const double kHalfPi = kPi / 2;
INSTANTIATE_TEST_SUITE_P(
    Mesh, Transforms,
    ::testing::Values(
        TransformCase{"identity", U::kM, 1, false, {0, 0, 0}, 0, 0, 0, kBoxLo, kBoxHi, 11.5},
        TransformCase{"cm", U::kCm, 1, false, {0, 0, 0}, 0, 0, 0, 0.01 * kBoxLo, 0.01 * kBoxHi, 11.5e-4},
        TransformCase{"mm", U::kMm, 1, false, {0, 0, 0}, 0, 0, 0, 1e-3 * kBoxLo, 1e-3 * kBoxHi, 11.5e-6},
        TransformCase{"cm_scale2", U::kCm, 2, false, {0, 0, 0}, 0, 0, 0, 0.02 * kBoxLo, 0.02 * kBoxHi, 4.6e-3},
        // The position is not scaled: p_W = position + R * scale * p.
        TransformCase{"scale_then_shift", U::kM, 2, false, {10, -5, 2}, 0, 0, 0,
                      {12, -6, 2.5}, {14, 1, 3.5}, 46},
        // yaw pi/2: (x, y, z) -> (-y, x, z)
        TransformCase{"yaw", U::kM, 1, false, {0, 0, 0}, 0, 0, kHalfPi, {-3, 1, 0.25}, {0.5, 2, 0.75}, 11.5},
        // pitch pi/2: (x, y, z) -> (z, y, -x)
        TransformCase{"pitch", U::kM, 1, false, {0, 0, 0}, 0, kHalfPi, 0, {0.25, -0.5, -2}, {0.75, 3, -1}, 11.5},
        // roll pi/2: (x, y, z) -> (x, -z, y)
        TransformCase{"roll", U::kM, 1, false, {0, 0, 0}, kHalfPi, 0, 0, {1, -0.75, -0.5}, {2, -0.25, 3}, 11.5},
        // ZYX order, Rz(yaw) Ry(pitch): (x, y, z) -> (-y, z, -x)  (Ry Rz would give (z, x, y))
        TransformCase{"yaw_pitch", U::kM, 1, false, {0, 0, 0}, 0, kHalfPi, kHalfPi, {-3, 0.25, -2}, {0.5, 0.75, -1}, 11.5},
        // y_up: (x, y, z) -> (x, z, -y)
        TransformCase{"y_up", U::kM, 1, true, {0, 0, 0}, 0, 0, 0, {1, 0.25, -3}, {2, 0.75, 0.5}, 11.5},
        // y_up first, then the pose: (x, z, -y) -> yaw pi/2 -> (-z, x, -y), then shift
        TransformCase{"y_up_then_yaw_shift", U::kCm, 100, true, {0, 0, 1}, 0, 0, kHalfPi,
                      {-0.75, 1, -2}, {-0.25, 2, 1.5}, 11.5}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Mesh, UnitNames) {
  EXPECT_EQ(mesh_units_from_string("cm"), MeshDef::Units::kCm);
  EXPECT_EQ(mesh_units_from_string("in"), std::nullopt);
  EXPECT_STREQ(to_string(MeshDef::Units::kMm), "mm");
  EXPECT_EQ(meters_per_unit(MeshDef::Units::kMm), 0.001);
}

// ---- errors: each message, in full where it names no assimp text -----------------------------
TEST(MeshErrors, MissingFileAndDirectory) {
  const TempDir dir;
  const std::string missing = dir.path("missing.obj");
  EXPECT_EQ(error_of(def_for(missing)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + missing + "' does not exist");
  const std::string folder = dir.path("");
  EXPECT_EQ(error_of(def_for(folder)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + folder + "' is not a regular file");
  EXPECT_EQ(error_of(def_for("")),
            "scenario.yaml:12:3: station.mesh: mesh file path is empty (expected a file name)");
}

TEST(MeshErrors, UnreadableFile) {
  const TempDir dir;
  const std::string locked = dir.write("locked.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  fs::permissions(locked, fs::perms::none);
  const std::string expected = "scenario.yaml:12:3: station.mesh: mesh file '" + locked + "' cannot be opened for reading";
  if (::geteuid() != 0) {
    EXPECT_EQ(error_of(def_for(locked)), expected);
    return;
  }
  // Root reads files without read permission: the load runs in a child turned into the user nobody.
  const pid_t child = ::fork();
  if (child == 0) {
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) _exit(3);
    _exit(error_of(def_for(locked)) == expected ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << (WEXITSTATUS(status) == 3 ? "cannot become nobody" : "another message");
}

// A file beyond the size limit is refused before assimp reads it (a sparse 300 MiB file: instant
// to make; assimp would fail on it with its own message after reading it all).
TEST(MeshErrors, AFileLargerThanTheLimitIsRefusedUnread) {
  const TempDir dir;
  const std::string big = dir.write("huge.stl", "solid x\n");
  fs::resize_file(big, 300u << 20);
  EXPECT_EQ(error_of(def_for(big)), "scenario.yaml:12:3: station.mesh: mesh file '" + big +
                                        "': too large for a mesh file (got 300.0 MiB, expected at most 256 MiB, the limit)");
}

TEST(MeshErrors, UnsupportedAndCorruptFilesQuoteAssimp) {
  const TempDir dir;
  const std::string text = dir.write("notes.xyz", "hello, I am not a mesh\n");
  EXPECT_EQ(error_of(def_for(text)),
            "scenario.yaml:12:3: station.mesh: cannot import mesh file '" + text +
                "': No suitable reader found for the file format of file \"" + text +
                "\". (expected OBJ, STL, PLY, DAE, glTF/GLB or another format assimp reads)");
  // A binary STL header announcing 10 facets, cut off after the header.
  const std::string stl = dir.write("cut.stl", std::string(80, 'x') + std::string("\x0a\0\0\0", 4));
  const std::string msg = error_of(def_for(stl));
  EXPECT_NE(msg.find("station.mesh: cannot import mesh file '" + stl + "': "), std::string::npos) << msg;
  EXPECT_NE(msg.find("STL"), std::string::npos) << msg;
  const std::string obj = dir.write("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  EXPECT_NE(error_of(def_for(obj)).find("': OBJ: vertex index out of range"), std::string::npos);
}

// assimp 5.2's PLY reader never returns on an element line without a count (found by
// tests/fuzz/fuzz_mesh; the input is tests/fuzz/regression/mesh/): docksim reads the header first.
TEST(MeshErrors, MalformedPlyHeadersAreRefusedBeforeAssimp) {
  const TempDir dir;
  const std::string vertices = "property float x\nproperty float y\nproperty float z\n";
  const std::string hang = dir.write("hang.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + vertices +
                                                     "element face (see below)\nv 1 2 3\n");
  EXPECT_EQ(error_of(def_for(hang)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + hang +
                "': PLY header line 7: bad element line (got 'element face (see below)', expected 'element NAME "
                "COUNT', COUNT an integer >= 0)");
  const std::string no_end = dir.write("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + vertices);
  EXPECT_NE(error_of(def_for(no_end)).find("': PLY header: no 'end_header' line in the first 89 bytes"),
            std::string::npos) << error_of(def_for(no_end));
  const std::string format = dir.write("format.ply", "ply\nformat ascii 2.0\nend_header\n");
  EXPECT_NE(error_of(def_for(format)).find("PLY header line 2: bad format line (got 'format ascii 2.0'"),
            std::string::npos);
  const std::string prop = dir.write("prop.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n");
  EXPECT_NE(error_of(def_for(prop)).find("PLY header line 3: property before any element"), std::string::npos);
  const std::string type = dir.write("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n");
  EXPECT_NE(error_of(def_for(type)).find("PLY header line 4: bad property line (got 'property real x'"),
            std::string::npos);
  // Counts the file cannot hold: assimp allocates what the header declares before it reads (a
  // 322-byte file declaring 2.2e9 vertices asked for 9 GB: tests/fuzz/regression/mesh/
  // ply-vertex-count-beyond-the-file.bin). ASCII: 3 properties take at least 6 bytes each.
  const std::string huge = dir.write("huge.ply", "ply\nformat ascii 1.0\nelement vertex 2222222228\n" + vertices +
                                                     "end_header\n0 0 0\n");
  EXPECT_EQ(error_of(def_for(huge)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + huge +
                "': PLY header line 3: element 'vertex' declares 2222222228 entries, which take at least 6 bytes each, "
                "but the file has 7 bytes left for them (expected a count the file holds)");
  // Binary: 3 floats are 12 bytes; 3 vertices fit in 36 bytes, 4 do not; the faces after them
  // (a uchar count each) are counted in what is left.
  const std::string bin_head = "ply\nformat binary_little_endian 1.0\nelement vertex 4\n" + vertices +
                               "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string short_bin = dir.write("short.ply", bin_head + std::string(36, '\0'));
  EXPECT_NE(error_of(def_for(short_bin)).find("PLY header line 3: element 'vertex' declares 4 entries, which take at "
                                              "least 12 bytes each, but the file has 36 bytes left"),
            std::string::npos) << error_of(def_for(short_bin));
  const std::string no_face_room = dir.write("no_face_room.ply", bin_head + std::string(48, '\0'));
  EXPECT_NE(error_of(def_for(no_face_room)).find("PLY header line 7: element 'face' declares 1 entries, which take at "
                                                 "least 1 bytes each, but the file has 0 bytes left"),
            std::string::npos) << error_of(def_for(no_face_room));
  // A count beyond 64 bits is not a count (it was read as 0: ply-element-count-overflow.bin).
  const std::string overflow = dir.write("overflow.ply", "ply\nformat ascii 1.0\nelement face 6000000000000000000000\n"
                                                         "property list uchar int vertex_indices\nend_header\n");
  EXPECT_NE(error_of(def_for(overflow)).find("PLY header line 3: bad element line"), std::string::npos)
      << error_of(def_for(overflow));
  // The body as the header lays it out: a face's list count within its type and the file
  // (assimp allocates a count before it reads the items: a count token of 4.3e13 asked for 11 GB,
  // tests/fuzz/regression/mesh/ply-list-count-beyond-the-file.bin).
  const std::string face_head = "ply\nformat ascii 1.0\nelement vertex 3\n" + vertices +
                                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string big_count = dir.write("big_count.ply", face_head + "43333333333333 0 1 2\n");
  EXPECT_NE(error_of(def_for(big_count)).find("PLY body: element 'face' entry 0: list count out of range (got "
                                              "43333333333333, expected at most 255 for a uchar count)"),
            std::string::npos) << error_of(def_for(big_count));
  const std::string short_list = dir.write("short_list.ply", face_head + "5 0 1 2\n");
  EXPECT_NE(error_of(def_for(short_list)).find("PLY body: element 'face' entry 0: the file ends before the values"),
            std::string::npos) << error_of(def_for(short_list));
  std::string bin_faces = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + vertices +
                          "element face 1\nproperty list int int vertex_indices\nend_header\n" + std::string(36, '\0');
  bin_faces += std::string("\xff\xff\xff\x0f", 4) + std::string(12, '\0');  // a count of 268435455 ints, 3 given
  const std::string bin_count = dir.write("bin_count.ply", bin_faces);
  EXPECT_NE(error_of(def_for(bin_count)).find("PLY body: element 'face' entry 0: the file ends before the values"),
            std::string::npos) << error_of(def_for(bin_count));
  // PLY content under another extension goes to assimp's PLY reader too, so it is checked too.
  const std::string disguised = dir.write("disguised.mesh", "ply\r\nformat ascii 1.0\r\nelement vertex x\r\n");
  EXPECT_NE(error_of(def_for(disguised)).find("PLY header line 3: bad element line"), std::string::npos);
  // A well-formed header with CRLF line ends, comments and a list property still loads.
  const std::string crlf = dir.write(
      "crlf.ply", "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 3\r\nproperty float x\r\n"
                  "property float y\r\nproperty float z\r\nelement face 1\r\nproperty list uchar int vertex_indices"
                  "\r\nend_header\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
  EXPECT_EQ(load_mesh(def_for(crlf)).triangles.size(), 1u);
  // A face index beyond the vertex count: assimp's PLY reader passes it on and its triangulation
  // read out of bounds (tests/fuzz/regression/mesh/ply-face-index-out-of-range.bin).
  const std::string index = dir.write(
      "index.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + vertices +
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                       "4 0 1 2 7\n");
  // A face without indices: an assertion (abort) in assimp's triangulation
  // (tests/fuzz/regression/mesh/ply-face-without-indices.bin).
  const std::string empty_face = dir.write(
      "empty_face.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + vertices +
                            "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                            "3 0 1 2\n0\n");
  EXPECT_NE(error_of(def_for(empty_face)).find("': face 1 of mesh 0 has no vertex indices (expected 3 or more per face)"),
            std::string::npos) << error_of(def_for(empty_face));
  EXPECT_EQ(error_of(def_for(index)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + index +
                "': face 0 of mesh 0 refers to vertex 7 (got an index out of range, expected < 3, the mesh's vertex "
                "count)");
  EXPECT_EQ(load_mesh(def_for(kData + "box.ply")).triangles.size(), 12u);
}

TEST(MeshErrors, NoMeshesNoFacesNoTriangles) {
  const TempDir dir;
  const std::string gltf = dir.write(
      "empty.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                        "nodes": [{"name": "nothing"}]})");
  EXPECT_EQ(error_of(def_for(gltf)), "scenario.yaml:12:3: station.mesh: mesh file '" + gltf +
                                         "' contains no meshes (got an empty scene, expected triangles)");
  const std::string points = dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_EQ(error_of(def_for(points)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + points +
                "' contains no faces (got 1 mesh(es) with vertices only, expected triangles)");
  const std::string lines = dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  EXPECT_EQ(error_of(def_for(lines)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + lines +
                "' contains no triangles (got 1 mesh(es) with only points or lines, expected faces)");
}

TEST(MeshErrors, NonFiniteVertices) {
  const TempDir dir;
  const std::string nan = dir.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(error_of(def_for(nan)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + nan +
                "' has a non-finite vertex (got vertex 1 of mesh 0 = (nan, 0, 0), expected finite "
                "coordinates)");
  // 1e39 overflows assimp's float32 to inf.
  const std::string big = dir.write("big.obj", "v 0 0 1e39\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(error_of(def_for(big)).find("has a non-finite vertex (got vertex 0 of mesh 0 = (0, 0, inf)"),
            std::string::npos);
  // Finite in the file, infinite after scaling.
  const std::string huge = dir.write("huge.obj", "v 3e38 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  MeshDef def = def_for(huge);
  def.scale = 1e300;
  EXPECT_EQ(error_of(def), "scenario.yaml:12:3: station.mesh: mesh file '" + huge +
                              "' has a non-finite vertex (got vertex 0 of mesh 0 = "
                              "(3.0000000054977558e+38, 0, 0) in the file, (inf, 0, 0) after scale "
                              "and pose, expected finite coordinates)");
}

TEST(MeshErrors, ZeroAreaAndDroppedDegenerates) {
  const TempDir dir;
  const std::string flat = dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  EXPECT_EQ(error_of(def_for(flat)),
            "scenario.yaml:12:3: station.mesh: mesh file '" + flat +
                "' has zero total area (got 2 triangle(s), all degenerate; expected area > 0)");
  // One good triangle and one collinear one: the bad one and its lone vertex are dropped.
  const std::string mixed =
      dir.write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n");
  const TriangleMesh m = load_mesh(def_for(mixed));
  EXPECT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.dropped_degenerate, 1u);
  EXPECT_DOUBLE_EQ(m.area(), 0.5);
}

TEST(MeshErrors, BadScaleAndPose) {
  const std::string box = kData + "box.obj";
  for (const double scale : {0.0, -1.0, std::nan("")}) {
    MeshDef def = def_for(box);
    def.scale = scale;
    std::ostringstream got;
    got.precision(17);
    got << scale;
    EXPECT_EQ(error_of(def), "scenario.yaml:12:3: station.mesh.scale: mesh scale must be positive "
                             "and finite (got " + got.str() + ", expected > 0)");
  }
  MeshDef def = def_for(box);
  def.position_W.y() = INFINITY;
  EXPECT_EQ(error_of(def), "scenario.yaml:12:3: station.mesh.position: mesh position must be finite "
                           "(got (0, inf, 0))");
  def = def_for(box);
  def.yaw = std::nan("");
  EXPECT_EQ(error_of(def), "scenario.yaml:12:3: station.mesh.yaw: mesh yaw must be finite (got nan)");
}

// ---- the shipped docking station (assets/stations/README.md) --------------------------------
constexpr double kMouthX = -2.60, kThroatX = -1.80, kBackX = 0.02;   // [m]
constexpr double kRi = 0.17, kRo = 0.19, kRm = 0.55, kRmo = 0.57;     // [m] radii
constexpr int kSegments = 64;
// Closed (x, r) wall profile, as in tools/gen_station.py.
const std::vector<std::pair<double, double>> kProfile = {
    {kMouthX, kRm}, {kThroatX, kRi}, {0, kRi}, {0, 0}, {kBackX, 0}, {kBackX, kRo}, {kThroatX, kRo}, {kMouthX, kRmo}};

TEST(Station, ObjAndStlAreTheSameDocumentedFunnel) {
  const TriangleMesh obj = load_mesh(def_for(kStations + "funnel_station.obj"));
  const TriangleMesh stl = load_mesh(def_for(kStations + "funnel_station.stl"));
  for (const TriangleMesh* m : {&obj, &stl}) {
    EXPECT_EQ(m->vertices.size(), 1346u);
    EXPECT_EQ(m->triangles.size(), 2688u);
    expect_bounds(*m, {kMouthX, -kRmo, -kRmo}, {kBackX, kRmo, kRmo}, 1e-6);  // float32 file
    EXPECT_TRUE(closed_and_oriented(*m));
  }
  EXPECT_TRUE(obj.bounds().min().isApprox(stl.bounds().min(), 1e-9));
  EXPECT_TRUE(obj.bounds().max().isApprox(stl.bounds().max(), 1e-9));
  EXPECT_NEAR(obj.area(), stl.area(), 1e-9 * stl.area());
  // Same vertices in the same order; assimp's OBJ number parser is not correctly rounded, so a
  // few differ by one float32 ulp.
  ASSERT_EQ(obj.vertices.size(), stl.vertices.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < obj.vertices.size(); ++i) {
    worst = std::max(worst, (obj.vertices[i] - stl.vertices[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 3e-7);
  EXPECT_EQ(obj.triangles, stl.triangles);
}

TEST(Station, VolumeAndAreaMatchTheRevolvedProfile) {
  const TriangleMesh m = load_mesh(def_for(kStations + "funnel_station.stl"));
  // Revolving with a regular N-gon of circumradius r: cross-sections scale by N sin(2pi/N)/(2pi);
  // each profile edge sweeps N planar trapezoids.
  const double n = kSegments, sn = std::sin(kPi / n), cn = std::cos(kPi / n);
  double volume = 0.0, area = 0.0;
  for (std::size_t i = 0; i < kProfile.size(); ++i) {
    const auto [x1, r1] = kProfile[i];
    const auto [x2, r2] = kProfile[(i + 1) % kProfile.size()];
    volume += kPi / 3.0 * (x1 - x2) * (r1 * r1 + r1 * r2 + r2 * r2);  // counter-clockwise profile
    area += n * (r1 + r2) * sn * std::hypot(x2 - x1, (r2 - r1) * cn);
  }
  volume *= n * std::sin(2 * kPi / n) / (2 * kPi);
  EXPECT_NEAR(signed_volume(m), volume, 1e-5 * volume);  // > 0: normals point out of the wall
  EXPECT_NEAR(m.area(), area, 1e-6 * area);
}

TEST(Station, MouthAndTubeAreOpenUpToTheBackPlate) {
  const TriangleMesh m = load_mesh(def_for(kStations + "funnel_station.obj"));
  // A bundle of lines parallel to the axis, out to r = 0.16 (hull radius 0.14), from 0.6 m in
  // front of the mouth to 1 mm before the goal: nothing in the way.
  for (const double r : {0.0, 0.07, 0.14, 0.16}) {
    for (int k = 0; k < 7; ++k) {
      const double a = 0.05 + 2 * kPi * k / 7;
      const Vector3d off(0, r * std::cos(a), r * std::sin(a));
      EXPECT_EQ(segment_hits(m, Vector3d(-3.2, 0, 0) + off, Vector3d(-0.001, 0, 0) + off), 0)
          << "r " << r << " angle " << a;
    }
  }
  // Through the back plate: two faces (inner at x = 0, outer at x = 0.02). Off-axis, so the
  // segment does not pass through the fan centre vertex.
  EXPECT_EQ(segment_hits(m, {-0.5, 0.003, 0.002}, {0.5, 0.003, 0.002}), 2);
  // Radially out through the tube and through the cone: inner and outer wall, a closed shell.
  for (const double x : {-1.05, -2.21}) {
    const Vector3d dir(0, std::cos(0.3), std::sin(0.3));
    EXPECT_EQ(segment_hits(m, Vector3d(x, 0, 0), Vector3d(x, 0, 0) + 0.8 * dir), 2) << "x " << x;
  }
}

TEST(Station, PlacedFacingPlusXAtTwoMetresDepth) {
  MeshDef def = def_for(kStations + "funnel_station.stl");
  def.position_W = {0, 0, 2};
  def.yaw = kPi;  // opening now faces +x
  const TriangleMesh m = load_mesh(def);
  expect_bounds(m, {-kBackX, -kRmo, 2 - kRmo}, {-kMouthX, kRmo, 2 + kRmo}, 1e-6);
}

}  // namespace
}  // namespace docksim

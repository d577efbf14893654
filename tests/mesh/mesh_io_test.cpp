#include "skyleaf/mesh/mesh_io.h"

#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io_internal.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

namespace skyleaf {
namespace {

using test::TempDir;
using test::write_file;

Mesh load(const std::string& path, MeshLoadReport* report = nullptr, const MeshLoadOptions& options = {}) {
  return load_mesh(path, options, report);
}

// Every face of the file is scored or skipped with a reason.
void expect_accounted(const MeshLoadReport& r) {
  EXPECT_EQ(r.faces_in_file, r.faces_scored + r.skipped_degenerate);
  EXPECT_EQ(r.skipped_degenerate, r.skipped_zero_area + r.skipped_repeated_index + r.skipped_too_few_corners);
}

// load_mesh(path) throws InputError naming the file and containing `fragment`.
void expect_input_error(const std::string& path, const std::string& fragment) {
  try {
    load(path);
    ADD_FAILURE() << "no exception for " << path;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << what;
  }
}

double total_area(const Mesh& mesh) {
  double a = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) a += triangle_area(mesh, t);
  return a;
}

std::size_t leaf_index(const Mesh& mesh, const std::string& name) {
  for (std::size_t i = 0; i < mesh.leaves.size(); ++i)
    if (mesh.leaves[i].name == name) return i;
  ADD_FAILURE() << "no leaf named " << name;
  return 0;
}

// A binary PLY by hand: double x, y, z; uint indices with a uchar count; short leaf_id.
template <typename T>
void put(std::string& out, T value, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  const uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  const bool host_big = first == 0;
  if (big_endian != host_big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

const std::vector<Vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {3, 0, 0}, {4, 0, 0}, {4, 1, 0}};
const std::vector<std::vector<uint32_t>> kSquareFaces = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
const std::vector<int16_t> kSquareLeaves = {5, 5, -2};

std::string binary_ply(bool big_endian, const std::vector<Vec3>& v = kSquare,
                       const std::vector<std::vector<uint32_t>>& f = kSquareFaces,
                       const std::vector<int16_t>& leaf = kSquareLeaves) {
  std::string s = "ply\nformat " + std::string(big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment by hand\nelement vertex " + std::to_string(v.size()) +
                  "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                  std::to_string(f.size()) + "\nproperty list uchar uint vertex_indices\nproperty short leaf_id\nend_header\n";
  for (const Vec3& p : v)
    for (int k = 0; k < 3; ++k) put(s, p[k], big_endian);
  for (std::size_t i = 0; i < f.size(); ++i) {
    put(s, static_cast<uint8_t>(f[i].size()), big_endian);
    for (uint32_t c : f[i]) put(s, c, big_endian);
    put(s, leaf[i], big_endian);
  }
  return s;
}

const char* const kAsciiSquare =
    "ply\n"
    "format ascii 1.0\n"
    "comment a square and a triangle \n"
    "obj_info written by hand\n"
    "element vertex 7\n"
    "property float x\n"
    "property float y\n"
    "property float z\n"
    "element face 3\n"
    "property list uchar int vertex_indices\n"
    "property uchar leaf_id\n"
    "end_header\n"
    "0 0 0 \n"
    "1 0 0 \n"
    "1 1 0 \n"
    "0 1 0 \n"
    "3 0 0 \n"
    "4 0 0 \n"
    "4 1 0 \n"
    "3 0 1 2 5 \n"
    "3 0 2 3 5 \n"
    "3 4 5 6 7 \n";

// ---------------------------------------------------------------- OBJ

TEST(MeshIoObj, QuadGivesTwoTrianglesOfOneSourceFace) {
  TempDir dir;
  write_file(dir / "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "quad.obj", &r);
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.triangle_source_face, (std::vector<uint32_t>{0, 0}));
  EXPECT_DOUBLE_EQ(total_area(m), 1.0);
  for (std::size_t t = 0; t < 2; ++t) EXPECT_DOUBLE_EQ(triangle_normal(m, t).z, 1.0);  // winding kept
  EXPECT_EQ(r.faces_in_file, 1u);
  EXPECT_EQ(r.polygons_triangulated, 1u);
  EXPECT_EQ(r.triangles, 2u);
  EXPECT_EQ(r.vertices, 4u);
  expect_accounted(r);
}

TEST(MeshIoObj, PentagonGivesThreeTriangles) {
  TempDir dir;
  write_file(dir / "penta.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "penta.obj", &r);
  ASSERT_EQ(m.triangle_count(), 3u);
  EXPECT_EQ(m.triangle_source_face, (std::vector<uint32_t>{0, 0, 0}));
  EXPECT_DOUBLE_EQ(total_area(m), 5.0);  // shoelace area of the pentagon
  expect_accounted(r);
}

TEST(MeshIoObj, ConcaveQuadIsSplitAlongTheInsideDiagonal) {
  // A chevron listed from a convex corner whose fan diagonal runs outside it.
  TempDir dir;
  write_file(dir / "dart.obj", "v 0 0 0\nv 2 -1 0\nv 1 0 0\nv 2 1 0\nf 2 3 4 1\n");
  const Mesh m = load(dir / "dart.obj");
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_DOUBLE_EQ(total_area(m), 1.0);
  for (std::size_t t = 0; t < 2; ++t) EXPECT_DOUBLE_EQ(triangle_normal(m, t).z, 1.0);
}

TEST(MeshIoObj, NegativeIndicesAreRelative) {
  TempDir dir;
  write_file(dir / "neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf -3 -2 -1\n");
  const Mesh m = load(dir / "neg.obj");
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.triangles[0], (std::array<uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<uint32_t, 3>{3, 4, 5}));
  EXPECT_EQ(m.triangle_source_face[1], 1u);
}

TEST(MeshIoObj, CrlfCommentsAndContinuation) {
  TempDir dir;
  write_file(dir / "crlf.obj",
             "# a comment\r\nmtllib x.mtl\r\nv 0 0 0\r\nv 1 0 0 # trailing comment\r\nv 1 1 0\r\nv 0 1 \\\r\n 0\r\n"
             "usemtl leafy\r\ns 1\r\nf 1 2 \\\r\n3 4\r\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "crlf.obj", &r);
  EXPECT_EQ(r.vertices, 4u);
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_DOUBLE_EQ(total_area(m), 1.0);
  EXPECT_EQ(r.leaf_source, "connected components");  // usemtl does not define leaves
}

TEST(MeshIoObj, SlashedCornerForms) {
  TempDir dir;
  write_file(dir / "slash.obj",
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
             "f 1//1 2//1 3//1\nf 1/1/1 3/3/1 4/2/1\nf 1/1 2/2 4/3\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "slash.obj", &r);
  ASSERT_EQ(m.triangle_count(), 3u);
  EXPECT_EQ(m.triangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
  write_file(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2/a 3\n");
  expect_input_error(dir / "bad.obj", ":4: face corner '2/a'");
}

TEST(MeshIoObj, GroupsAreLeaves) {
  TempDir dir;
  write_file(dir / "groups.obj",
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
             "g stem\nusemtl wood\nf 1 2 3\ng blade one\nf 2 4 3\ng stem\nf 1 3 4\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "groups.obj", &r);
  EXPECT_EQ(r.leaf_source, "obj groups");
  ASSERT_EQ(m.leaves.size(), 2u);
  EXPECT_EQ(m.leaves[0].name, "stem");
  EXPECT_EQ(m.leaves[1].name, "blade one");
  EXPECT_EQ(m.triangle_leaf, (std::vector<uint32_t>{0, 1, 0}));
}

TEST(MeshIoObj, ObjectsAreLeavesWhenThereAreNoGroups) {
  TempDir dir;
  write_file(dir / "objects.obj", "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no b\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf 4 5 6\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "objects.obj", &r);
  EXPECT_EQ(r.leaf_source, "obj objects");
  ASSERT_EQ(m.leaves.size(), 2u);
  EXPECT_EQ(m.leaves[1].name, "b");
}

TEST(MeshIoObj, OneGroupFallsBackToComponents) {
  TempDir dir;
  write_file(dir / "one.obj", "g all\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\nf 4 5 6\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "one.obj", &r);
  EXPECT_EQ(r.leaf_source, "connected components");
  ASSERT_EQ(m.leaves.size(), 2u);
  EXPECT_EQ(m.leaves[0].name, "component_0");
}

TEST(MeshIoObj, LeafyGroupIsSplitIntoComponents) {
  // Like the Arbaro wheat: one "leaves" group holds many separate blades.
  TempDir dir;
  write_file(dir / "wheat.obj",
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 9 0 0\nv 9 1 0\nv 8 0 0\n"
             "g stem\nf 7 8 9\ng Leaves\nf 1 2 3\nf 4 5 6\ng leaf_single\nf 7 9 8\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "wheat.obj", &r);
  EXPECT_EQ(r.leaf_source, "obj groups");
  ASSERT_EQ(m.leaves.size(), 4u);
  EXPECT_EQ(m.leaves[0].name, "stem");
  EXPECT_EQ(m.leaves[1].name, "Leaves:0");
  EXPECT_EQ(m.leaves[2].name, "Leaves:1");
  EXPECT_EQ(m.leaves[3].name, "leaf_single");  // one piece keeps its name
  EXPECT_EQ(r.groups_split_into_components, (std::vector<std::string>{"Leaves"}));
}

// ---------------------------------------------------------------- PLY

TEST(MeshIoPly, AsciiLeafIdAsUchar) {
  TempDir dir;
  write_file(dir / "a.ply", kAsciiSquare);
  MeshLoadReport r;
  const Mesh m = load(dir / "a.ply", &r);
  EXPECT_EQ(r.leaf_source, "ply face leaf_id");
  ASSERT_EQ(m.leaves.size(), 2u);
  EXPECT_EQ(m.leaves[0].name, "leaf_5");
  EXPECT_EQ(m.leaves[0].file_id, 5);
  EXPECT_EQ(m.leaves[1].file_id, 7);
  EXPECT_EQ(m.triangle_leaf, (std::vector<uint32_t>{0, 0, 1}));
  expect_accounted(r);
}

TEST(MeshIoPly, OrganIdAsIntAndAnyPropertyOrder) {
  TempDir dir;
  write_file(dir / "o.ply",
             "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty uchar red\r\nproperty double z\r\n"
             "property float y\r\nproperty double x\r\nproperty uchar green\r\nproperty uchar blue\r\n"
             "element face 1\r\nproperty int organ_id\r\nproperty list int int vertex_index\r\nend_header\r\n"
             "1 0 0 0 2 3\r\n1 0 0 1 2 3\r\n1 7 1 0 2 3\r\n-12 3 0 1 2\r\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "o.ply", &r);
  EXPECT_EQ(r.leaf_source, "ply face organ_id");
  ASSERT_EQ(m.leaves.size(), 1u);
  EXPECT_EQ(m.leaves[0].file_id, -12);
  EXPECT_EQ(m.positions[2], Vec3(0, 1, 7));
}

TEST(MeshIoPly, BinaryLittleAndBigEndianMatchAscii) {
  TempDir dir;
  write_file(dir / "a.ply", kAsciiSquare);
  const Mesh ascii = load(dir / "a.ply");
  for (const bool big : {false, true}) {
    const std::string path = dir / (big ? "be.ply" : "le.ply");
    write_file(path, binary_ply(big));
    MeshLoadReport r;
    const Mesh m = load(path, &r);
    EXPECT_EQ(m.positions, ascii.positions) << path;
    EXPECT_EQ(m.triangles, ascii.triangles) << path;
    EXPECT_EQ(m.triangle_leaf, ascii.triangle_leaf) << path;
    ASSERT_EQ(m.leaves.size(), 2u);
    EXPECT_EQ(m.leaves[1].file_id, -2);  // short, signed
    expect_accounted(r);
  }
}

TEST(MeshIoLeaves, VertexColourLabelsTakeTheMajority) {
  TempDir dir;
  write_file(dir / "c.ply",
             "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
             "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
             "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
             "0 0 0 0 255 255 255\n1 0 0 0 255 255 255\n0 1 0 0 255 255 255\n"
             "1 1 0 9 8 7 255\n2 1 0 9 8 7 128\n2 2 0 9 8 7 255\n"
             "3 0 1 2\n3 1 3 2\n3 3 4 5\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "c.ply", &r);
  EXPECT_EQ(r.leaf_source, "ply vertex colour (majority per face)");
  ASSERT_EQ(m.leaves.size(), 2u);
  EXPECT_EQ(m.leaves[0].name, "colour_0_255_255");
  EXPECT_EQ(m.leaves[1].name, "colour_9_8_7");  // alpha is not part of the label
  EXPECT_EQ(m.triangle_leaf, (std::vector<uint32_t>{0, 0, 1}));  // face 1 has 2 of 3 cyan corners
  EXPECT_EQ(r.faces_straddling_labels, 1u);
}

TEST(MeshIoLeaves, ComponentsJoinDuplicatedVertices) {
  // Two triangles of one quad with the shared edge's vertices duplicated, and a
  // separate triangle: two components.
  TempDir dir;
  write_file(dir / "dup.ply",
             "ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
             "0 0 0\n1 0 0\n1 1 0\n0 0 0\n1 1 0\n0 1 0\n5 5 5\n6 5 5\n5 6 5\n"
             "3 0 1 2\n3 3 4 5\n3 6 7 8\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "dup.ply", &r);
  EXPECT_EQ(r.leaf_source, "connected components");
  ASSERT_EQ(m.leaves.size(), 2u);
  EXPECT_EQ(m.triangle_leaf, (std::vector<uint32_t>{0, 0, 1}));
  EXPECT_EQ(m.positions.size(), 9u);  // welded for connectivity only
}

TEST(MeshIoLeaves, ClosedShellsAndTheirWinding) {
  // A tetrahedron wound outward and a copy wound inward.
  TempDir dir;
  write_file(dir / "tet.obj",
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"
             "v 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\nf 5 6 7\nf 5 8 6\nf 6 8 7\nf 7 8 5\n");
  MeshLoadReport r;
  load(dir / "tet.obj", &r);
  EXPECT_EQ(r.leaves, 2u);
  EXPECT_EQ(r.closed_leaves, 2u);
  EXPECT_EQ(r.closed_leaves_inward, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
}

// ---------------------------------------------------------------- frame

TEST(MeshIoFrame, YUpUnitsAndNorth) {
  TempDir dir;
  // Y-up, centimetres: (10, 20, -30) is 10 cm east, 20 cm up, 30 cm north.
  // The triangle origin → east → north is counter-clockwise seen from above.
  write_file(dir / "p.obj", "v 10 20 -30\nv 0 0 0\nv 1 0 0\nv 0 0 -1\nf 2 3 4\n");
  MeshLoadOptions o;
  o.up = MeshLoadOptions::Up::kY;
  o.unit_to_m = parse_unit("cm");
  Mesh m = load(dir / "p.obj", nullptr, o);
  EXPECT_NEAR(m.positions[0].x, 0.1, 1e-15);
  EXPECT_NEAR(m.positions[0].y, 0.3, 1e-15);
  EXPECT_NEAR(m.positions[0].z, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(triangle_normal(m, 0).z, 1.0);  // a rotation: the winding still faces up
  // Turned 90° clockwise: file north points east, file east points south.
  o.north_deg = 90.0;
  m = load(dir / "p.obj", nullptr, o);
  EXPECT_NEAR(m.positions[0].x, 0.3, 1e-15);
  EXPECT_NEAR(m.positions[0].y, -0.1, 1e-15);
  EXPECT_NEAR(m.positions[0].z, 0.2, 1e-15);
  // Z-up millimetres, turned 30°: file north (0, 1000, 0) mm lands at azimuth 30°.
  write_file(dir / "n.obj", "v 0 1000 0\nv 0 0 0\nv 1 0 0\nf 1 2 3\n");
  MeshLoadOptions z;
  z.unit_to_m = parse_unit("mm");
  z.north_deg = 30.0;
  m = load(dir / "n.obj", nullptr, z);
  EXPECT_NEAR(azimuth_of(m.positions[0]), deg_to_rad(30.0), 1e-12);
  EXPECT_NEAR(glm::length(m.positions[0]), 1.0, 1e-12);
}

TEST(MeshIoFrame, ParseUnit) {
  EXPECT_EQ(parse_unit("m"), 1.0);
  EXPECT_EQ(parse_unit("cm"), 0.01);
  EXPECT_EQ(parse_unit("mm"), 0.001);
  try {
    parse_unit("inch");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'inch'"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- skipped faces

TEST(MeshIoSkipped, RepeatedIndexAndZeroAreaAreCounted) {
  TempDir dir;
  write_file(dir / "deg.obj",
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 0 0 0\n"
             "f 1 2 3\nf 1 1 2\nf 1 2 4\nf 1 2 5\nf 1 2 3 3\nf 1 2 4 3\n");
  MeshLoadReport r;
  const Mesh m = load(dir / "deg.obj", &r);
  EXPECT_EQ(r.faces_in_file, 6u);
  EXPECT_EQ(r.skipped_repeated_index, 2u);  // f 1 1 2, f 1 2 3 3
  EXPECT_EQ(r.skipped_zero_area, 2u);       // collinear 1 2 4; vertex 5 coincides with 1
  EXPECT_EQ(r.faces_scored, 2u);
  // The quad 1 2 4 3 has a flat corner at 2: ear clipping still covers it exactly.
  EXPECT_DOUBLE_EQ(total_area(m), 0.5 + 1.0);
  EXPECT_EQ(r.zero_area_triangles_in_polygons, 0u);
  EXPECT_EQ(m.triangle_source_face, (std::vector<uint32_t>{0, 5, 5}));
  expect_accounted(r);
  // Each reason is reported with where it first happened.
  const std::set<std::string> warnings(r.warnings.begin(), r.warnings.end());
  EXPECT_EQ(warnings.count("skipped 2 zero-area faces (first at line 8)"), 1u);
  EXPECT_EQ(warnings.count("skipped 2 faces that repeat a vertex index (first at line 7)"), 1u);
}

TEST(MeshIoSkipped, PlyFaceWithTooFewCorners) {
  TempDir dir;
  write_file(dir / "few.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n2 0 1\n");
  MeshLoadReport r;
  load(dir / "few.ply", &r);
  EXPECT_EQ(r.skipped_too_few_corners, 1u);
  expect_accounted(r);
}

// ---------------------------------------------------------------- errors

TEST(MeshIoErrors, MissingFileAndUnknownExtension) {
  TempDir dir;
  expect_input_error(dir / "nothing.obj", "no such file");
  write_file(dir / "x.stl", "solid x\n");
  expect_input_error(dir / "x.stl", "'.stl'; expected .obj or .ply");
  write_file(dir / "UPPER.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(load(dir / "UPPER.OBJ").triangle_count(), 1u);
}

TEST(MeshIoErrors, TruncatedBinaryPly) {
  TempDir dir;
  const std::string full = binary_ply(false);
  write_file(dir / "t.ply", full.substr(0, full.size() - 5));
  expect_input_error(dir / "t.ply", "truncated");
}

TEST(MeshIoErrors, TruncatedAsciiPly) {
  TempDir dir;
  const std::string full = kAsciiSquare;
  write_file(dir / "t.ply", full.substr(0, full.find("3 4 5 6")));
  expect_input_error(dir / "t.ply", "file ends inside face 2 (0-based)");
  write_file(dir / "short_row.ply", full.substr(0, full.find("3 0 2 3 5")) + "3 0 2\n3 4 5 6 7\n");
  expect_input_error(dir / "short_row.ply", ":21: face 1 (0-based) has fewer values");
}

TEST(MeshIoErrors, HeaderLiesAboutCounts) {
  TempDir dir;
  std::string s = binary_ply(true);
  s.replace(s.find("element vertex 7"), 16, "element vertex 9");
  write_file(dir / "lie.ply", s);
  expect_input_error(dir / "lie.ply", "truncated");
}

TEST(MeshIoErrors, HugeDeclaredCountThrowsFast) {
  TempDir dir;
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 100000000\nproperty list uchar int vertex_indices\nend_header\n";
  s.resize(1024, '\0');
  write_file(dir / "huge.ply", s);
  // Without a reserve of 10^8 vertices: mesh_io_faults_test.cpp checks it under RLIMIT_AS.
  expect_input_error(dir / "huge.ply", "100000000 vertex elements");
  std::string a = "ply\nformat ascii 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n";
  write_file(dir / "huge_ascii.ply", a);
  expect_input_error(dir / "huge_ascii.ply", "cannot hold them");
}

TEST(MeshIoErrors, IndexOutOfRange) {
  TempDir dir;
  write_file(dir / "oob.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  expect_input_error(dir / "oob.obj", ":4: face vertex index 9 is out of range");
  write_file(dir / "oob_neg.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n");
  expect_input_error(dir / "oob_neg.obj", ":3: face vertex index -3 is out of range");
  write_file(dir / "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expect_input_error(dir / "zero.obj", ":4: face vertex index 0");
  std::string ply = kAsciiSquare;
  ply.replace(ply.find("3 4 5 6 7"), 9, "3 4 5 60 7");
  write_file(dir / "oob.ply", ply);
  expect_input_error(dir / "oob.ply", ":22: face 2 (0-based): vertex index 60 is out of range");
  write_file(dir / "oob_bin.ply", binary_ply(false, kSquare, {{0, 1, 2}, {0, 2, 3}, {4, 5, 7}}));
  expect_input_error(dir / "oob_bin.ply", "face 2 (element index, 0-based): vertex index 7 is out of range");
  write_file(dir / "novert.ply",
             "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n3 0 1 2\n");
  expect_input_error(dir / "novert.ply", ":10: face 0 (0-based): vertex index 0 is out of range; the file has 0 vertices");
}

TEST(MeshIoErrors, NonFiniteVertex) {
  TempDir dir;
  write_file(dir / "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error(dir / "nan.obj", ":2: vertex 2 has a non-finite coordinate 'nan'");
  write_file(dir / "inf.obj", "v 0 0 0\nv 1 1e999 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error(dir / "inf.obj", ":2: vertex 2 has a non-finite");
  std::string ply = kAsciiSquare;
  ply.replace(ply.find("1 1 0 \n"), 7, "1 inf 0 \n");
  write_file(dir / "nan.ply", ply);
  expect_input_error(dir / "nan.ply", ":15: vertex 2 (0-based) has a non-finite coordinate");
  std::vector<Vec3> v = kSquare;
  v[3].y = std::numeric_limits<double>::quiet_NaN();
  write_file(dir / "nan_bin.ply", binary_ply(true, v));
  expect_input_error(dir / "nan_bin.ply", "vertex 3 (element index, 0-based) has a non-finite coordinate");
}

TEST(MeshIoErrors, EmptyMesh) {
  TempDir dir;
  write_file(dir / "empty.obj", "# nothing\nv 0 0 0\n");
  expect_input_error(dir / "empty.obj", "no faces");
  write_file(dir / "empty.ply",
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 0\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n");
  expect_input_error(dir / "empty.ply", "no faces");
  write_file(dir / "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  expect_input_error(dir / "flat.obj", "no faces");
}

TEST(MeshIoErrors, BadSyntax) {
  TempDir dir;
  write_file(dir / "v.obj", "v 0 0\n");
  expect_input_error(dir / "v.obj", ":1: vertex needs 3 coordinates");
  write_file(dir / "w.obj", "v 0 zero 0\n");
  expect_input_error(dir / "w.obj", ":1: vertex coordinate 'zero' is not a number");
  write_file(dir / "notply.ply", "PLY\nformat ascii 1.0\nend_header\n");
  expect_input_error(dir / "notply.ply", "not a PLY file");
  write_file(dir / "fmt.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n");
  expect_input_error(dir / "fmt.ply", ":2: unknown PLY format");
  std::string ply = kAsciiSquare;
  ply.replace(ply.find("uchar leaf_id"), 13, "float leaf_id");
  write_file(dir / "fid.ply", ply);
  expect_input_error(dir / "fid.ply", "leaf_id' must be an integer type");
}

TEST(MeshIoErrors, EveryTruncationOfABinaryPlyThrows) {
  TempDir dir;
  const std::string full = binary_ply(false);
  const std::string path = dir / "cut.ply";
  for (std::size_t n = 0; n < full.size(); ++n) {
    write_file(path, full.substr(0, n));
    try {
      load(path);
      ADD_FAILURE() << "prefix of " << n << " bytes loaded";
    } catch (const InputError&) {
    }
  }
  write_file(path, full);
  EXPECT_EQ(load(path).triangle_count(), 3u);
}

// ---------------------------------------------------------------- writers

Mesh small_scored_mesh() {
  Mesh m;
  m.positions = {{0.1, 0.2, 0.3}, {1.0 / 3.0, 0, 0}, {1, 1, 0}, {0, 1, 1e-7}, {-5, 2, 3}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}};  // consistently wound, so OpenMesh keeps indices
  m.triangle_leaf = {1, 1, 0};
  m.triangle_source_face = {0, 1, 2};
  m.leaves = {Leaf{"stem", -1, false}, Leaf{"blade one", -1, true}};
  return m;
}

TEST(MeshIoWrite, ScoredPlyRoundTrips) {
  TempDir dir;
  const Mesh m = small_scored_mesh();
  const std::vector<std::pair<std::string, std::vector<double>>> props = {
      {"flux_w", {1.0 / 3.0, 1e-300, 123456789.123456789}}, {"par", {-0.0, 2.5, std::nextafter(1.0, 2.0)}}};
  for (const bool binary : {true, false}) {
    const std::string path = dir / (binary ? "b.ply" : "a.ply");
    write_scored_ply(path, m, props, binary);
    MeshLoadReport r;
    const Mesh back = load(path, &r);
    EXPECT_EQ(r.leaf_source, "ply face leaf_id");
    EXPECT_EQ(back.triangles, m.triangles);
    ASSERT_EQ(back.positions.size(), m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i)
      for (int k = 0; k < 3; ++k)  // x, y, z are floats
        EXPECT_EQ(static_cast<float>(back.positions[i][k]), static_cast<float>(m.positions[i][k])) << binary;
    ASSERT_EQ(back.leaves.size(), 2u);
    EXPECT_EQ(back.leaves[0].name, "blade one");  // leaves in order of first face, names from the header
    EXPECT_EQ(back.leaves[0].file_id, 1);
    EXPECT_EQ(back.leaves[1].name, "stem");
    const auto read = read_ply_face_properties(path);
    ASSERT_EQ(read.size(), 2u);
    for (std::size_t p = 0; p < 2; ++p) {
      EXPECT_EQ(read[p].first, props[p].first);
      ASSERT_EQ(read[p].second.size(), 3u);
      for (std::size_t t = 0; t < 3; ++t) EXPECT_EQ(read[p].second[t], props[p].second[t]) << binary;
    }
    EXPECT_TRUE(std::signbit(read[1].second[0]));

    // OpenMesh reads it too, custom properties included.
    const mesh_io::OpenMeshView om = mesh_io::read_with_openmesh(path, {"flux_w", "par"});
    ASSERT_EQ(om.faces.size(), 3u);
    EXPECT_EQ(om.leaf_id, (std::vector<int>{1, 1, 0}));
    ASSERT_EQ(om.properties.size(), 2u);
    for (std::size_t p = 0; p < 2; ++p) EXPECT_EQ(om.properties[p], props[p].second);
    for (std::size_t t = 0; t < 3; ++t)
      EXPECT_EQ(om.faces[t], (std::vector<uint32_t>{m.triangles[t][0], m.triangles[t][1], m.triangles[t][2]}));
  }
}

TEST(MeshIoWrite, ScoredPlyWithoutPropertiesAndLeavesNoTemporaries) {
  TempDir dir;
  write_scored_ply(dir / "s.ply", small_scored_mesh(), {});
  write_scored_ply(dir / "s.ply", small_scored_mesh(), {});
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  EXPECT_EQ(load(dir / "s.ply").triangle_count(), 3u);
}

TEST(MeshIoWrite, ScoredPlyChecksItsArguments) {
  TempDir dir;
  EXPECT_THROW(write_scored_ply(dir / "x.ply", small_scored_mesh(), {{"flux", {1.0}}}), std::logic_error);
  EXPECT_THROW(write_scored_ply(dir / "x.ply", small_scored_mesh(), {{"bad name", {1.0, 2.0, 3.0}}}), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.ply"));
}

TEST(MeshIoWrite, ObjRoundTripKeepsLeaves) {
  TempDir dir;
  const Mesh m = small_scored_mesh();
  write_obj(dir / "m.obj", m);
  MeshLoadReport r;
  const Mesh back = load(dir / "m.obj", &r);
  EXPECT_EQ(r.leaf_source, "obj groups");
  ASSERT_EQ(back.leaves.size(), 2u);
  EXPECT_EQ(back.leaves[0].name, "stem");
  EXPECT_EQ(back.leaves[1].name, "blade one");
  ASSERT_EQ(back.triangle_count(), 3u);
  for (std::size_t t = 0; t < 3; ++t) {
    const uint32_t f = back.triangle_source_face[t];  // faces are written leaf by leaf
    EXPECT_EQ(back.triangles[t], m.triangles[f == 0 ? 2 : f - 1]);
    EXPECT_EQ(back.leaves[back.triangle_leaf[t]].name, m.leaves[m.triangle_leaf[f == 0 ? 2 : f - 1]].name);
  }
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back.positions[i][k], m.positions[i][k], 1e-8 * (1 + std::abs(m.positions[i][k])));
}

// ---------------------------------------------------------------- real plants

std::string plant(const std::string& relative) { return std::string(SKYLEAF_SHARED_DIR) + "/plants/" + relative; }

#define SKIP_IF_ABSENT(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "real plant not found: " << (path)

std::vector<std::size_t> leaf_sizes(const Mesh& m) {
  std::vector<std::size_t> n(m.leaves.size(), 0);
  for (uint32_t l : m.triangle_leaf) ++n[l];
  return n;
}

TEST(MeshIoRealPlants, ArbaroWheat) {
  const std::string path = plant("wheat_helios_arbaro/wheat.obj");
  SKIP_IF_ABSENT(path);
  MeshLoadOptions o;
  o.up = MeshLoadOptions::Up::kY;
  MeshLoadReport r;
  const Mesh m = load(path, &r, o);
  EXPECT_EQ(r.vertices, 45668u);
  EXPECT_EQ(r.faces_in_file, 57624u);
  EXPECT_EQ(r.polygons_triangulated, 17983u);
  EXPECT_EQ(r.triangles, 75607u);
  EXPECT_EQ(r.skipped_degenerate, 0u);
  expect_accounted(r);
  // trunk, stems_1, and the "leaves" group split into its 1 715 blades of 20 triangles.
  EXPECT_EQ(r.leaf_source, "obj groups");
  EXPECT_EQ(r.groups_split_into_components, (std::vector<std::string>{"leaves"}));
  ASSERT_EQ(m.leaves.size(), 1717u);
  const std::vector<std::size_t> n = leaf_sizes(m);
  EXPECT_EQ(n[leaf_index(m, "trunk")] + n[leaf_index(m, "stems_1")], 75607u - 1715u * 20u);
  std::size_t blades = 0;
  for (std::size_t l = 0; l < m.leaves.size(); ++l)
    if (m.leaves[l].name.rfind("leaves:", 0) == 0) {
      ++blades;
      EXPECT_EQ(n[l], 20u) << m.leaves[l].name;
    }
  EXPECT_EQ(blades, 1715u);
  EXPECT_EQ(r.non_manifold_edges, 1715u);  // one per leaf base, kept
  const Bounds b = mesh_bounds(m);
  EXPECT_NEAR(b.hi.z - b.lo.z, 0.59, 0.01);  // Y-up file: its height is now z
  // OpenMesh's PolyMesh sees the same faces (it duplicates vertices at the non-manifold
  // edges rather than dropping faces).
  EXPECT_EQ(mesh_io::read_with_openmesh(path, {}).faces.size(), r.faces_in_file);
}

TEST(MeshIoRealPlants, WhiteBirch) {
  const std::string path = plant("white_birch_helios/white_birch.obj");
  SKIP_IF_ABSENT(path);
  MeshLoadReport r;
  const Mesh m = load(path, &r);
  EXPECT_EQ(r.faces_in_file, 20267u);
  EXPECT_EQ(r.triangles, 39239u);
  EXPECT_EQ(r.skipped_degenerate, 0u);
  expect_accounted(r);
  EXPECT_EQ(r.leaf_source, "obj objects");
  EXPECT_EQ(r.groups_split_into_components, (std::vector<std::string>{"leaves.003"}));
  ASSERT_EQ(m.leaves.size(), 1296u);  // the wood and 1 295 leaves
  EXPECT_EQ(m.leaves[0].name, "tree.003");
  const Bounds b = mesh_bounds(m);
  EXPECT_NEAR(b.hi.z - b.lo.z, 16.2, 0.1);
  EXPECT_NEAR(b.lo.z, 0.0, 1e-9);
}

TEST(MeshIoRealPlants, McCormickSorghum) {
  const std::string path = plant("sorghum_mccormick_phenomenal/segmentedMesh.ply");
  SKIP_IF_ABSENT(path);
  MeshLoadOptions o;
  o.unit_to_m = parse_unit("mm");
  MeshLoadReport r;
  const Mesh m = load(path, &r, o);
  EXPECT_EQ(r.vertices, 31873u);
  EXPECT_EQ(r.faces_in_file, 63742u);
  EXPECT_EQ(r.skipped_zero_area, 10u);
  EXPECT_EQ(r.skipped_degenerate, 10u);
  EXPECT_EQ(r.triangles, 63732u);
  expect_accounted(r);
  EXPECT_EQ(r.leaf_source, "ply vertex colour (majority per face)");
  EXPECT_EQ(m.leaves.size(), 8u);  // stem + 7 leaves
  leaf_index(m, "colour_0_255_255");
  EXPECT_EQ(r.faces_straddling_labels, 1779u);
  const Bounds b = mesh_bounds(m);
  EXPECT_NEAR(b.hi.z - b.lo.z, 0.733, 0.002);
}

TEST(MeshIoRealPlants, SyntheticMaize) {
  const std::string path = plant("maize_synthetic_phenomenal/synthetic_plant.ply");
  SKIP_IF_ABSENT(path);
  MeshLoadOptions o;
  o.unit_to_m = parse_unit("cm");
  MeshLoadReport r;
  const Mesh m = load(path, &r, o);
  EXPECT_EQ(r.faces_in_file, 11922u);
  EXPECT_EQ(r.triangles, 11922u);
  expect_accounted(r);
  EXPECT_EQ(r.leaf_source, "connected components");
  EXPECT_EQ(m.leaves.size(), 16u);  // stem + 15 leaves
  EXPECT_EQ(r.closed_leaves, 16u);
  EXPECT_EQ(r.closed_leaves_inward, 15u);  // the leaves; the stem is wound outward
  const Bounds b = mesh_bounds(m);
  EXPECT_NEAR(b.hi.z - b.lo.z, 1.79, 0.01);
}

TEST(MeshIoRealPlants, PlyReaderAgreesWithOpenMesh) {
  for (const char* relative : {"maize_synthetic_phenomenal/synthetic_plant.ply", "sorghum_mccormick_phenomenal/segmentedMesh.ply"}) {
    const std::string path = plant(relative);
    SKIP_IF_ABSENT(path);
    MeshLoadReport r;
    const Mesh m = load(path, &r);
    const mesh_io::OpenMeshView om = mesh_io::read_with_openmesh(path, {});
    ASSERT_EQ(om.faces.size(), r.faces_in_file) << path;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      const std::vector<uint32_t>& f = om.faces[m.triangle_source_face[t]];
      ASSERT_EQ(f.size(), 3u);
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k)
          ASSERT_NEAR(m.corner(t, c)[k], om.positions[f[static_cast<std::size_t>(c)]][k], 1e-4) << path << " triangle " << t;
    }
  }
}

}  // namespace
}  // namespace skyleaf

#include "skyleaf/score/leaf_table.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <random>

namespace skyleaf {
namespace {

// A unit cube's 12 triangles, outward faces, as one leaf. With `split_seams` every face
// has its own 4 corners (as plant files duplicate vertices along seams), so only the
// weld closes the shell.
void add_cube(Mesh& mesh, const Vec3& at, bool split_seams, const std::string& name) {
  const uint32_t leaf = static_cast<uint32_t>(mesh.leaves.size());
  mesh.leaves.push_back({name, -1, true});
  const std::array<std::array<int, 4>, 6> faces = {{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                    {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  auto corner = [&](int i) { return at + Vec3{double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}; };
  const uint32_t shared = static_cast<uint32_t>(mesh.positions.size());
  if (!split_seams)
    for (int i = 0; i < 8; ++i) mesh.positions.push_back(corner(i));
  for (const auto& f : faces) {
    std::array<uint32_t, 4> v{};
    for (int k = 0; k < 4; ++k) {
      if (split_seams) {
        v[static_cast<std::size_t>(k)] = static_cast<uint32_t>(mesh.positions.size());
        mesh.positions.push_back(corner(f[static_cast<std::size_t>(k)]));
      } else {
        v[static_cast<std::size_t>(k)] = shared + static_cast<uint32_t>(f[static_cast<std::size_t>(k)]);
      }
    }
    for (const std::array<uint32_t, 3>& t : {std::array<uint32_t, 3>{v[0], v[1], v[2]}, std::array<uint32_t, 3>{v[0], v[2], v[3]}}) {
      mesh.triangles.push_back(t);
      mesh.triangle_leaf.push_back(leaf);
      mesh.triangle_source_face.push_back(static_cast<uint32_t>(mesh.triangle_source_face.size()));
    }
  }
}

void add_square(Mesh& mesh, const Vec3& at, const std::string& name) {
  const uint32_t leaf = static_cast<uint32_t>(mesh.leaves.size());
  mesh.leaves.push_back({name, -1, true});
  const uint32_t b = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {at, at + Vec3{1, 0, 0}, at + Vec3{1, 1, 0}, at + Vec3{0, 1, 0}});
  for (const std::array<uint32_t, 3>& t : {std::array<uint32_t, 3>{b, b + 1, b + 2}, std::array<uint32_t, 3>{b, b + 2, b + 3}}) {
    mesh.triangles.push_back(t);
    mesh.triangle_leaf.push_back(leaf);
    mesh.triangle_source_face.push_back(static_cast<uint32_t>(mesh.triangle_source_face.size()));
  }
}

TEST(LeafTable, ClosedShellsWithAndWithoutSeamsOpenLeavesAndRemovedFaces) {
  Mesh mesh;
  add_cube(mesh, Vec3{0, 0, 0}, false, "cube");
  add_cube(mesh, Vec3{3, 0, 0}, true, "seamed cube");
  add_square(mesh, Vec3{6, 0, 0}, "square");
  add_cube(mesh, Vec3{9, 0, 0}, true, "open cube");
  mesh.triangles.pop_back();  // the open cube loses a triangle: two edges used once
  mesh.triangle_leaf.pop_back();
  mesh.triangle_source_face.pop_back();
  EXPECT_EQ(closed_shell_leaves(mesh), (std::vector<uint8_t>{1, 1, 0, 0}));
}

TEST(LeafTable, AnEdgeUsedThreeTimesIsNotClosedAndMinusZeroWeldsWithZero) {
  Mesh mesh;
  add_cube(mesh, Vec3{-1, -1, -1}, true, "cube through the origin's planes");  // corners at 0 and −1
  for (Vec3& p : mesh.positions)
    for (int i = 0; i < 3; ++i)
      if (p[i] == 0.0 && (&p - mesh.positions.data()) % 2 == 0) p[i] = -0.0;  // half the zeros negative
  EXPECT_EQ(closed_shell_leaves(mesh), (std::vector<uint8_t>{1}));
  mesh.triangles.push_back(mesh.triangles[0]);  // a repeated triangle: its edges used three times
  mesh.triangle_leaf.push_back(0);
  mesh.triangle_source_face.push_back(12);
  EXPECT_EQ(closed_shell_leaves(mesh), (std::vector<uint8_t>{0}));
}

TEST(LeafTable, InterleavedLeavesAndLeavesOfFewerThanFourTriangles) {
  // Two cubes whose triangles alternate in the file, shuffled vertices, and a leaf of
  // 2 triangles sharing the first cube's corners: it stays open, the cube closed.
  Mesh a;
  add_cube(a, Vec3{0, 0, 0}, false, "a");
  add_cube(a, Vec3{2, 0, 0}, false, "b");
  Mesh mesh = a;
  std::mt19937_64 rng(7);
  std::vector<uint32_t> order(a.positions.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  for (std::size_t v = 0; v < order.size(); ++v) mesh.positions[order[v]] = a.positions[v];
  mesh.triangles.clear();
  mesh.triangle_leaf.clear();
  for (std::size_t k = 0; k < 12; ++k)
    for (std::size_t t : {k, k + 12}) {
      std::array<uint32_t, 3> tri = a.triangles[t];
      for (uint32_t& v : tri) v = order[v];
      mesh.triangles.push_back(tri);
      mesh.triangle_leaf.push_back(a.triangle_leaf[t]);
    }
  mesh.leaves.push_back({"pair", -1, true});
  for (std::size_t t : {0, 2}) {
    mesh.triangles.push_back(mesh.triangles[t]);
    mesh.triangle_leaf.push_back(2);
  }
  mesh.triangle_source_face.assign(mesh.triangles.size(), 0);
  EXPECT_EQ(closed_shell_leaves(mesh), (std::vector<uint8_t>{1, 1, 0}));
}

TEST(LeafTable, NoLeafOfFourTrianglesNeedsNoEdges) {
  Mesh mesh;
  for (int i = 0; i < 5; ++i) add_square(mesh, Vec3{2.0 * i, 0, 0}, "s" + std::to_string(i));
  EXPECT_EQ(closed_shell_leaves(mesh), std::vector<uint8_t>(5, 0));
  EXPECT_TRUE(closed_shell_leaves(Mesh{}).empty());
}

TEST(LeafTable, TheSameForAnyThreadCount) {
  // Enough vertices for the parallel sorts to split: 3000 cubes, every third open.
  Mesh mesh;
  for (int i = 0; i < 3000; ++i) add_cube(mesh, Vec3{2.0 * (i % 50), 2.0 * (i / 50), 0.0}, i % 2 == 0, std::to_string(i));
  std::vector<uint8_t> expected(3000, 1);
  for (std::size_t l = 0; l < 3000; l += 3) {
    expected[l] = 0;
    const auto it = std::find(mesh.triangle_leaf.begin(), mesh.triangle_leaf.end(), static_cast<uint32_t>(l));
    const std::size_t t = static_cast<std::size_t>(it - mesh.triangle_leaf.begin());
    mesh.triangles[t] = mesh.triangles[t + 1];  // a repeated triangle instead of one of its own
  }
  std::vector<uint8_t> one, two;
  tbb::task_arena(1).execute([&] { one = closed_shell_leaves(mesh); });
  tbb::task_arena(2).execute([&] { two = closed_shell_leaves(mesh); });
  EXPECT_EQ(one, expected);
  EXPECT_EQ(two, expected);
}

}  // namespace
}  // namespace skyleaf

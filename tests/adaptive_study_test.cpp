#include "skyleaf/adaptive_study.h"

#include "skyleaf/atomic_file.h"
#include "skyleaf/mesh_io.h"
#include "skyleaf/plant_generator.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace skyleaf {
namespace {

TEST(AdaptiveStudy, LeafSubsetIsFixedBySeedAndKeepsNonReceiversOut) {
  CanopyParams c;
  c.target_triangles = 2000;
  const Mesh mesh = make_canopy(c);
  std::vector<uint8_t> receiver(mesh.triangle_count(), 1);
  receiver[0] = 0;  // a non-receiver stays one
  const std::vector<uint8_t> a = sample_receiving_leaves(mesh, receiver, 10, 3);
  const std::vector<uint8_t> b = sample_receiving_leaves(mesh, receiver, 10, 3);
  const std::vector<uint8_t> other = sample_receiving_leaves(mesh, receiver, 10, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, other);
  EXPECT_EQ(a[0], 0);
  std::vector<uint8_t> leaves(mesh.leaves.size(), 0);
  for (std::size_t t = 0; t < a.size(); ++t)
    if (a[t]) leaves[mesh.triangle_leaf[t]] = 1;
  EXPECT_EQ(std::count(leaves.begin(), leaves.end(), 1), 10);
  EXPECT_EQ(sample_receiving_leaves(mesh, receiver, 0, 3), receiver);
}

TEST(AdaptiveStudy, TableOnASmallCanopy) {
  const test::TempDir dir;
  CanopyParams c;
  c.target_triangles = 800;
  c.plot_size_x = c.plot_size_y = 0.5;
  c.canopy_top = 0.5;
  c.leaf_length = 0.1;
  c.leaf_width = 0.05;
  const std::string plant = dir / "canopy.obj";
  write_obj(plant, make_canopy(c));
  AdaptiveStudyOptions o;
  o.lights = {64, 1024};
  o.tolerances = {0.01, 0.1};
  o.reference.samples_per_side = 64;
  o.reference.target_relative_se = 0.02;
  const AdaptiveStudy study = run_adaptive_study(plant, "canopy", ScoreOptions{}, o);
  ASSERT_EQ(study.skies.size(), 2u);
  for (const AdaptiveSkyResult& s : study.skies) {
    ASSERT_EQ(s.rows.size(), 4u);
    const AdaptiveRow& fixed = s.rows[1];
    EXPECT_EQ(fixed.vs_finest.max, 0.0);
    EXPECT_GT(s.rows[0].vs_finest.median, 0.0);
    EXPECT_LT(s.rows[2].rays, fixed.rays) << s.sky.label;
    EXPECT_LT(s.rows[3].rays, s.rows[2].rays) << s.sky.label;
    EXPECT_LT(s.rows[2].vs_finest.median, 0.01) << s.sky.label;
    EXPECT_TRUE(s.has_reference);
    EXPECT_LT(fixed.vs_reference.median, 0.05) << s.sky.label;
  }
  const std::string table = format_adaptive_table(study);
  EXPECT_NE(table.find("| adaptive, tolerance 0.010 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| fixed p = 1024 |"), std::string::npos) << table;
  std::printf("%s", table.c_str());
}

}  // namespace
}  // namespace skyleaf

// A .can scene loaded as a plant (what `skyleaf score scene.can` and skyleaf.caribu
// share): the mesh, labels and report read_can gives, scaled by the unit; a pattern
// file as its tile; and the reader's refusals passed through.
#include "../caribu/caribu_test_files.h"

#include <skyleaf/score/can_plant.h>

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

using test::caribu_file;
using test::expect_input_error;

TEST(CanPlant, HoldsWhatReadCanGivesWithItsLabels) {
  const CanScene can = read_can(caribu_file("filterT.can"));
  const CanPlant c = read_can_plant(caribu_file("filterT.can"), 1.0);
  EXPECT_EQ(c.plant.plant_path, caribu_file("filterT.can"));
  ASSERT_EQ(c.plant.mesh.triangle_count(), can.mesh.triangle_count());
  EXPECT_EQ(c.plant.mesh.positions.size(), can.mesh.positions.size());
  for (std::size_t i = 0; i < can.mesh.positions.size(); ++i) EXPECT_EQ(c.plant.mesh.positions[i].z, can.mesh.positions[i].z);
  EXPECT_EQ(c.plant.report.faces_in_file, 192u);
  EXPECT_EQ(c.triangle_label, can.triangle_label);
  ASSERT_EQ(c.labels.size(), 1u);
  EXPECT_EQ(c.labels[0].organ, 101);
  EXPECT_GE(c.plant.load_seconds, 0.0);
  EXPECT_EQ(c.plant.scene, nullptr);  // not built: the caller builds it, periodic or not
}

TEST(CanPlant, LoadsInTheUnitOfTheLoadOptions) {
  MeshLoadOptions load;
  load.unit_to_m = 0.01;  // filterT's layers at 5, 10, 15 (cm)
  const PreparedPlant p = load_can_plant(caribu_file("filterT.can"), load);
  double top = 0.0;
  for (const Vec3& v : p.mesh.positions) top = std::max(top, v.z);
  EXPECT_NEAR(top, 0.15, 1e-15);
}

TEST(CanPlant, PatternIsThePeriodicTileOfItsDomain) {
  const PeriodicOptions o = pattern_periodic(caribu_file("maize.8"), 1.0);
  ASSERT_TRUE(o.plot.has_value());
  EXPECT_NEAR(o.plot->x_m, 3.2, 1e-15);
  EXPECT_NEAR(o.plot->y_m, 3.125, 1e-15);
  const PeriodicOptions cm = pattern_periodic(caribu_file("maize.8"), 0.01);
  EXPECT_NEAR(cm.plot->x_m, 0.032, 1e-15);
}

TEST(CanPlant, RefusalsNameTheFile) {
  expect_input_error([] { read_can_plant("/nonexistent/scene.can", 1.0); }, {"/nonexistent/scene.can"});
  expect_input_error([] { pattern_periodic("/nonexistent/p.8", 1.0); }, {"/nonexistent/p.8", "cannot open"});
}

}  // namespace
}  // namespace skyleaf

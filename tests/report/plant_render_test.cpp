#include "skyleaf/report/plant_render.h"

#include "skyleaf/report/colormap.h"
#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/report/canvas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace skyleaf {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Rgb kGrey{200, 200, 200};
constexpr Rgb kWhite{255, 255, 255};

// The plant is drawn left of the colour bar; the test shapes are taller than
// wide, so they are centred well inside the left two thirds of the image.
int search_width(const RgbImage& image) { return image.width * 2 / 3; }

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive
  bool empty() const { return x1 < x0; }
  int cx() const { return (x0 + x1) / 2; }
  int cy() const { return (y0 + y1) / 2; }
};

// Bounding box of the pixels of the plant area having one of `colors`.
Box find(const RgbImage& image, std::vector<Rgb> colors) {
  Box b;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < search_width(image); ++x)
      for (const Rgb& c : colors)
        if (image.get(x, y) == c) {
          b.x0 = std::min(b.x0, x);
          b.y0 = std::min(b.y0, y);
          b.x1 = std::max(b.x1, x);
          b.y1 = std::max(b.y1, y);
        }
  return b;
}

void add_triangle(Mesh& m, Vec3 a, Vec3 b, Vec3 c) {
  const auto n = static_cast<uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {a, b, c});
  m.triangles.push_back({n, n + 1, n + 2});
  m.triangle_leaf.push_back(0);
}

// Axis-aligned rectangle from two opposite corners, spanning two axes (the
// third coordinate constant), as two triangles sharing the diagonal.
void add_rect(Mesh& m, Vec3 lo, Vec3 hi) {
  const auto n = static_cast<uint32_t>(m.positions.size());
  if (lo.z == hi.z) m.positions.insert(m.positions.end(), {lo, {hi.x, lo.y, lo.z}, hi, {lo.x, hi.y, lo.z}});
  else m.positions.insert(m.positions.end(), {lo, {hi.x, lo.y, lo.z}, hi, {lo.x, lo.y, hi.z}});
  m.triangles.push_back({n, n + 1, n + 2});
  m.triangles.push_back({n, n + 2, n + 3});
  m.triangle_leaf.insert(m.triangle_leaf.end(), {0, 0});
}

PlantRenderStyle range(double lo, double hi) {
  PlantRenderStyle s;
  s.min_value = lo;
  s.max_value = hi;
  return s;
}

PlantView top() { return parse_plant_view("top"); }

TEST(PlantRender, ImageHasTheViewSize) {
  Mesh m;
  add_rect(m, {0, 0, 0}, {1, 2, 0});
  EXPECT_EQ(render_plant(m, {1.0, 2.0}, PlantView{}, {}).width(), 900);
  EXPECT_EQ(render_plant(m, {1.0, 2.0}, PlantView{}, {}).height(), 700);
  const RgbImage small = render_plant(m, {1.0, 2.0}, parse_plant_view("se,width=640,height=480"), {}).to_image();
  EXPECT_EQ(small.width, 640);
  EXPECT_EQ(small.height, 480);
}

TEST(PlantRender, LargeTriangleFacingTheCameraHasItsColour) {
  Mesh m;
  add_triangle(m, {0, 0, 0}, {2, 0, 0}, {1, 3, 0});  // apex to the north
  const Rgb expected = colormap_viridis(0.5);        // head-on: no shading
  const RgbImage image = render_plant(m, {5.0}, top(), range(0.0, 10.0)).to_image();
  const Box b = find(image, {expected});
  ASSERT_FALSE(b.empty());
  EXPECT_GT(b.y1 - b.y0, image.height / 2);  // fitted to the image
  EXPECT_NEAR(double(b.x1 - b.x0) / (b.y1 - b.y0), 2.0 / 3.0, 0.02);
  EXPECT_EQ(image.get(b.cx(), b.cy()), expected);
  // North is up: the apex is the top row, the base the bottom row.
  EXPECT_EQ(image.get(b.cx(), b.y0 + 2), expected);
  EXPECT_NE(image.get(b.x0 + 2, b.y0 + 2), expected);
  EXPECT_EQ(image.get(b.x0 + 2, b.y1), expected);
  EXPECT_EQ(image.get(b.x1 - 2, b.y1), expected);
}

TEST(PlantRender, NearerTriangleWinsInEitherOrder) {
  const Rgb far_c = colormap_viridis(0.2), near_c = colormap_viridis(0.8);
  for (const bool near_first : {false, true}) {
    Mesh m;
    std::vector<double> values;
    const auto far_rect = [&] { add_rect(m, {0, 0, 0}, {1, 2, 0}); values.insert(values.end(), {2, 2}); };
    const auto near_rect = [&] { add_rect(m, {0.25, 0.5, 1}, {0.75, 1.5, 1}); values.insert(values.end(), {8, 8}); };
    if (near_first) near_rect(), far_rect();
    else far_rect(), near_rect();
    const RgbImage image = render_plant(m, values, top(), range(0.0, 10.0)).to_image();
    const Box b = find(image, {far_c, near_c});
    ASSERT_FALSE(b.empty());
    EXPECT_EQ(image.get(b.cx(), b.cy()), near_c) << near_first;
    EXPECT_EQ(image.get(b.x0 + 3, b.y0 + 3), far_c) << near_first;
  }
}

TEST(PlantRender, SideViewDepthAndHandedness) {
  // Seen from the south, y = 0 is nearer than y = 1, and east is on the right.
  Mesh m;
  add_rect(m, {-1, 1, 0}, {1, 1, 4});        // far wall
  add_rect(m, {-0.5, 0, 1}, {0.5, 0, 3});    // near panel in front of it
  add_rect(m, {0.7, 0.5, 0}, {0.9, 0.5, 0.5});  // small panel at the east end
  const std::vector<double> values = {2, 2, 8, 8, 6, 6};
  const RgbImage image = render_plant(m, values, parse_plant_view("south,el=0"), range(0.0, 10.0)).to_image();
  const Box wall = find(image, {colormap_viridis(0.2), colormap_viridis(0.8), colormap_viridis(0.6)});
  ASSERT_FALSE(wall.empty());
  EXPECT_EQ(image.get(wall.cx(), wall.cy()), colormap_viridis(0.8));
  const Box east = find(image, {colormap_viridis(0.6)});
  ASSERT_FALSE(east.empty());
  EXPECT_GT(east.x0, wall.cx());
  EXPECT_GT(east.y0, wall.cy());  // near the ground: low in the picture
}

TEST(PlantRender, SharedEdgesLeaveNoGaps) {
  const Rgb a = colormap_viridis(0.2), b = colormap_viridis(0.8);
  Mesh square;  // two triangles sharing the diagonal
  add_rect(square, {0, 0, 0}, {1, 2, 0});
  RgbImage image = render_plant(square, {2, 8}, top(), range(0.0, 10.0)).to_image();
  Box box = find(image, {a, b});
  ASSERT_FALSE(box.empty());
  int count_a = 0, count_b = 0;
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x) {
      const Rgb c = image.get(x, y);
      ASSERT_TRUE(c == a || c == b) << x << "," << y;
      count_a += c == a;
      count_b += c == b;
    }
  EXPECT_NEAR(double(count_a) / count_b, 1.0, 0.02);

  // A 12-gon fanned around its centre, windings alternating: every slope of
  // edge meets at the centre, and every pixel inside must be coloured.
  Mesh fan;
  std::vector<double> values;
  for (int k = 0; k < 12; ++k) {
    const double t0 = kTwoPi * k / 12, t1 = kTwoPi * (k + 1) / 12;
    const Vec3 p0{std::cos(t0), std::sin(t0), 0}, p1{std::cos(t1), std::sin(t1), 0};
    if (k % 2 == 0) add_triangle(fan, {0, 0, 0}, p0, p1);
    else add_triangle(fan, {0, 0, 0}, p1, p0);
    values.push_back(k % 2 == 0 ? 2 : 8);
  }
  // (A lower image keeps the round fan inside the searched left part.)
  image = render_plant(fan, values, parse_plant_view("top,height=500"), range(0.0, 10.0)).to_image();
  box = find(image, {a, b});
  ASSERT_FALSE(box.empty());
  const double cx = 0.5 * (box.x0 + box.x1), cy = 0.5 * (box.y0 + box.y1);
  const double inner = 0.5 * (box.y1 - box.y0) * std::cos(kPi / 12) - 2.0;
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x) {
      if (std::hypot(x - cx, y - cy) > inner) continue;
      const Rgb c = image.get(x, y);
      ASSERT_TRUE(c == a || c == b) << x << "," << y;
    }
}

TEST(PlantRender, NonFiniteValuesAreGrey) {
  Mesh m;
  add_rect(m, {0, 0, 0}, {1, 2, 0});
  add_rect(m, {2, 0, 0}, {3, 2, 0});
  const double inf = std::numeric_limits<double>::infinity();
  const RgbImage image = render_plant(m, {kNaN, inf, 3.0, 3.0}, top(), {}).to_image();
  const Box grey = find(image, {kGrey});
  ASSERT_FALSE(grey.empty());
  EXPECT_GT(grey.x1 - grey.x0, 50);
  // The finite values alone set the range: one value, mid-scale.
  EXPECT_FALSE(find(image, {colormap_viridis(0.5)}).empty());
  // All NaN still renders, grey.
  EXPECT_FALSE(find(render_plant(m, {kNaN, kNaN, kNaN, kNaN}, top(), {}).to_image(), {kGrey}).empty());
}

TEST(PlantRender, EmptyAndDegenerateMeshesRender) {
  const RgbImage empty = render_plant(Mesh{}, {}, PlantView{}, {}).to_image();
  EXPECT_EQ(empty.width, 900);
  EXPECT_EQ(empty.height, 700);
  bool note = false;  // something drawn in the plant area: the note
  for (int y = 0; y < empty.height && !note; ++y)
    for (int x = 0; x < search_width(empty) && !note; ++x) note = empty.get(x, y) != kWhite;
  EXPECT_TRUE(note);

  Mesh bad;
  add_triangle(bad, {0, 0, 0}, {1, 1, 1}, {2, 2, 2});            // collinear
  add_triangle(bad, {0, 0, 0}, {0, 0, 0}, {0, 0, 0});            // a point
  add_triangle(bad, {0, 0, 0}, {kNaN, 0, 0}, {1, 0, 1});          // not finite
  add_triangle(bad, {0, 0, 0}, {1, 0, 0}, {0, 0, 1});             // edge-on from above
  EXPECT_NO_THROW(render_plant(bad, {1, 2, 3, 4}, top(), {}));
  EXPECT_NO_THROW(render_plant(bad, {1, 2, 3, 4}, PlantView{}, {}));
  Mesh single;  // one finite triangle among non-finite positions
  add_triangle(single, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  single.positions.push_back({kNaN, kNaN, kNaN});
  EXPECT_FALSE(find(render_plant(single, {1}, top(), range(0, 1)).to_image(), {colormap_viridis(1)}).empty());
}

TEST(PlantRender, LogScaleWithZeros) {
  Mesh m;
  for (int i = 0; i < 4; ++i) add_rect(m, {i, 0, 0}, {i + 0.8, 6, 0});
  PlantRenderStyle log;
  log.log_scale = true;
  const RgbImage image = render_plant(m, {0, 0, 1, 1, 10, 10, 100, 100}, top(), log).to_image();
  const Box lowest = find(image, {colormap_viridis(0.0)});  // 0 and 1
  const Box highest = find(image, {colormap_viridis(1.0)});  // 100, the easternmost
  ASSERT_FALSE(lowest.empty());
  ASSERT_FALSE(highest.empty());
  EXPECT_GT(highest.x0, lowest.x1);  // from above, east is on the right
  EXPECT_FALSE(find(image, {colormap_viridis(0.5)}).empty());
  EXPECT_NO_THROW(render_plant(m, std::vector<double>(8, 0.0), top(), log));
  log.min_value = 0.0;
  EXPECT_THROW(render_plant(m, std::vector<double>(8, 1.0), top(), log), InputError);
}

TEST(PlantRender, RejectsBadStyleAndMismatchedValues) {
  Mesh m;
  add_rect(m, {0, 0, 0}, {1, 2, 0});
  EXPECT_THROW(render_plant(m, {1, 2}, top(), range(5, 5)), InputError);
  EXPECT_THROW(render_plant(m, {1, 2}, top(), range(0, std::numeric_limits<double>::infinity())),
               InputError);
  EXPECT_THROW(render_plant(m, {1}, top(), {}), std::logic_error);
  PlantView v;
  v.width = 10;
  EXPECT_THROW(render_plant(m, {1, 2}, v, {}), InputError);
  m.triangles.push_back({0, 1, 99});
  EXPECT_THROW(render_plant(m, {1, 2, 3}, top(), {}), std::logic_error);
}

TEST(PlantRender, ParsesViews) {
  PlantView v = parse_plant_view("az=135,el=30");
  EXPECT_EQ(v.azimuth_deg, 135.0);
  EXPECT_EQ(v.elevation_deg, 30.0);
  v = parse_plant_view("top");
  EXPECT_EQ(v.elevation_deg, 90.0);
  EXPECT_EQ(v.azimuth_deg, 180.0);
  EXPECT_EQ(parse_plant_view("south").azimuth_deg, 180.0);
  EXPECT_EQ(parse_plant_view("south").elevation_deg, 30.0);
  EXPECT_EQ(parse_plant_view("East").azimuth_deg, 90.0);
  EXPECT_EQ(parse_plant_view("north").azimuth_deg, 0.0);
  EXPECT_EQ(parse_plant_view("west").azimuth_deg, 270.0);
  EXPECT_EQ(parse_plant_view("north-west").azimuth_deg, 315.0);
  v = parse_plant_view(" South , el = -15 , width=1200,height=800");
  EXPECT_EQ(v.azimuth_deg, 180.0);
  EXPECT_EQ(v.elevation_deg, -15.0);
  EXPECT_EQ(v.width, 1200);
  EXPECT_EQ(v.height, 800);
  for (const char* bad : {"", "up", "az=", "az=abc", "el=91", "az=1,,el=2", "width=10",
                          "height=1.5", "zoom=2", "az=nan"}) {
    try {
      parse_plant_view(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("az=135,el=30"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace skyleaf

// The Cairo canvas: what a saved picture holds, in each format, checked by reading it
// back (PNG through Cairo's decoder; SVG and PDF as text).
#include "skyleaf/report/canvas.h"

#include "skyleaf/core/error.h"
#include "skyleaf/report/colormap.h"
#include "skyleaf/report/plant_render.h"
#include "skyleaf/report/scalar_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>

#include <unistd.h>

namespace skyleaf {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("skyleaf_canvas_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Canvas sample_page() {
  Canvas c(120, 80);
  c.fill_rect(10, 10, 40, 30, Rgb{200, 30, 40});
  c.line({0, 70.5}, {120, 70.5}, Rgb{0, 0, 255}, 1.0);
  c.fill_triangle({60, 10}, {110, 10}, {110, 60}, Rgb{0, 128, 0});
  TextStyle label;
  label.halign = HAlign::kCentre;
  c.text({60, 45}, "axis <label> & °C", label);
  return c;
}

TEST(Canvas, PngDecodesWithTheSizeAndColours) {
  const std::string dir = fresh_dir("png");
  const Canvas page = sample_page();
  page.save(dir + "/page.png", PictureFormat::kPng);
  const RgbImage back = read_png(dir + "/page.png");
  EXPECT_EQ(back.width, 120);
  EXPECT_EQ(back.height, 80);
  EXPECT_EQ(back.get(30, 25), (Rgb{200, 30, 40}));
  EXPECT_EQ(back.get(100, 15), (Rgb{0, 128, 0}));  // inside the triangle
  EXPECT_EQ(back.get(65, 55), (Rgb{255, 255, 255}));  // outside it: background
  EXPECT_EQ(back.get(5, 70), (Rgb{0, 0, 255}));    // the line on its pixel row
  EXPECT_EQ(back.rgb, page.to_image().rgb);         // what tests inspect is what is saved
}

TEST(Canvas, SvgIsXmlWithItsText) {
  const std::string dir = fresh_dir("svg");
  sample_page().save(dir + "/page.svg", PictureFormat::kSvg);
  const std::string svg = read_text(dir + "/page.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"120"), std::string::npos);
  EXPECT_NE(svg.find(">axis &lt;label&gt; &amp; \xC2\xB0" "C</text>"), std::string::npos);  // escaped
  EXPECT_EQ(svg.find("<image"), std::string::npos);  // all vectors
  EXPECT_NE(svg.rfind("</svg>"), std::string::npos);
}

TEST(Canvas, PdfIsOneCompletePage) {
  const std::string dir = fresh_dir("pdf");
  sample_page().save(dir + "/page.pdf", PictureFormat::kPdf);
  const std::string pdf = read_text(dir + "/page.pdf");
  ASSERT_GT(pdf.size(), 200u);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/Type /Page"), std::string::npos);
  EXPECT_NE(pdf.find("%%EOF", pdf.size() - 8), std::string::npos);
  EXPECT_NE(pdf.find("/FontFile"), std::string::npos);  // the font is embedded
  // No creation date: the same drawing saves to the same bytes.
  sample_page().save(dir + "/again.pdf", PictureFormat::kPdf);
  EXPECT_EQ(read_text(dir + "/again.pdf"), pdf);
}

TEST(Canvas, TextIsMeasuredInTheRealFont) {
  const double one = text_width_px("W", 14.0);
  EXPECT_GT(one, 10.0);  // DejaVu Sans W is about 0.99 em
  EXPECT_LT(one, 16.0);
  EXPECT_GT(text_width_px("WWW", 14.0), 2.9 * one);
  EXPECT_GT(text_width_px("iiii", 14.0), 0.0);
  EXPECT_LT(text_width_px("iiii", 14.0), text_width_px("WWWW", 14.0));  // proportional, not 5×7 cells
  EXPECT_GT(text_width_px("bold", 14.0, true), text_width_px("bold", 14.0));
}

TEST(Canvas, PastedPagesKeepTheirPixelsAndText) {
  Canvas wide(240, 80);
  wide.paste(sample_page(), 120, 0);
  const RgbImage image = wide.to_image();
  EXPECT_EQ(image.get(150, 25), (Rgb{200, 30, 40}));
  EXPECT_EQ(image.get(30, 25), (Rgb{255, 255, 255}));
  const std::string dir = fresh_dir("paste");
  wide.save(dir + "/wide.svg", PictureFormat::kSvg);
  EXPECT_NE(read_text(dir + "/wide.svg").find("translate(180 45)"), std::string::npos);  // the label moved too
}

TEST(Canvas, FailedSaveNamesTheFileAndLeavesNothing) {
  const std::string dir = fresh_dir("fail");
  const std::string path = dir + "/missing/page.svg";
  try {
    sample_page().save(path, PictureFormat::kSvg);
    ADD_FAILURE() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  // An older picture stays whole when the new one cannot be written.
  const std::string old = dir + "/page.png";
  sample_page().save(old, PictureFormat::kPng);
  const std::string before = read_text(old);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(dir.c_str(), W_OK) != 0) {  // root may write anyway
    EXPECT_THROW(Canvas(10, 10).save(old, PictureFormat::kPng), IoError);
    EXPECT_EQ(read_text(old), before);
  }
  fs::permissions(dir, fs::perms::owner_all);
}

TEST(Canvas, ReadPngRejectsWhatIsNoPng) {
  const std::string dir = fresh_dir("bad");
  std::ofstream(dir + "/text.png") << "not a png";
  for (const std::string& path : {dir + "/text.png", dir + "/absent.png"}) {
    try {
      read_png(path);
      ADD_FAILURE() << "no exception for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

// A 64 × 64 fisheye whose east half (the left, looking up) is bright.
Canvas east_bright_fisheye() {
  FloatImage field = make_float_image(64, 64, 1, 0.0f);
  std::vector<std::uint8_t> mask(64 * 64, 0);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double dx = x + 0.5 - 32.0, dy = y + 0.5 - 32.0;
      if (dx * dx + dy * dy > 32.0 * 32.0) continue;
      mask[static_cast<std::size_t>(y * 64 + x)] = 1;
      field.at(x, y) = x < 32 ? 10.0f : 0.0f;
    }
  ScalarMapStyle style;
  style.units = "W/m\xC2\xB2/sr";
  style.sky_fisheye = true;
  style.min_value = 0.0;
  style.max_value = 10.0;
  return render_scalar_map(field, mask, style);
}

TEST(Canvas, SkyFisheyeHasCompassRingsAndEastOnTheLeft) {
  const Canvas map = east_bright_fisheye();
  const std::string dir = fresh_dir("fisheye");
  map.save(dir + "/sky.png", PictureFormat::kPng);
  const RgbImage png = read_png(dir + "/sky.png");
  // 64 pixels magnified 8 times at (16 + 24, 16 + 24): the east (left) middle is bright.
  const int x0 = 40, y0 = 40;
  EXPECT_EQ(png.get(x0 + 100, y0 + 200), colormap_viridis(1.0));  // east, left of the zenith
  EXPECT_EQ(png.get(x0 + 412, y0 + 200), colormap_viridis(0.0));  // west, right
  EXPECT_EQ(png.get(x0 + 2, y0 + 2), (Rgb{255, 255, 255}));       // outside the horizon
  map.save(dir + "/sky.svg", PictureFormat::kSvg);
  const std::string svg = read_text(dir + "/sky.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  std::map<std::string, double> x, y;
  const std::regex label(R"re(translate\(([-\d.e]+) ([-\d.e]+)\)[^>]*>([NESW]|[0-9]+°)</text>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it) {
    x[(*it)[3]] = std::stod((*it)[1]);
    y[(*it)[3]] = std::stod((*it)[2]);
  }
  for (const char* name : {"N", "E", "S", "W", "30°", "60°", "90°"}) EXPECT_TRUE(x.count(name)) << name;
  EXPECT_LT(x["E"], x["W"]);  // looking up, east is on the left
  EXPECT_LT(y["N"], y["S"]);  // north up
  EXPECT_LT(x["30°"], x["60°"]);  // rings labelled outward
  EXPECT_LT(x["60°"], x["90°"]);
  EXPECT_EQ(svg.find("<image") != std::string::npos, true);  // the sky's pixels stay a raster
}

TEST(Canvas, PlantPngHasTheColourMapColour) {
  Mesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.triangle_leaf = {0, 0};
  PlantRenderStyle style;
  style.min_value = 0.0;
  style.max_value = 10.0;
  const std::string dir = fresh_dir("plant");
  render_plant(m, {7.5, 7.5}, parse_plant_view("top"), style).save(dir + "/plant.png", PictureFormat::kPng);
  const RgbImage png = read_png(dir + "/plant.png");
  EXPECT_EQ(png.width, 900);
  EXPECT_EQ(png.height, 700);
  // Seen head-on from above, the square has exactly its colour in the middle of the plant area.
  int hits = 0;
  for (int x = 100; x < 600; x += 50) hits += png.get(x, 350) == colormap_viridis(0.75);
  EXPECT_GE(hits, 8);
}

}  // namespace
}  // namespace skyleaf

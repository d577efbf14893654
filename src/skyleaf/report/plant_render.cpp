#include "skyleaf/report/plant_render.h"

#include "skyleaf/report/colormap.h"
#include "skyleaf/report/colour_scale.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"
#include "skyleaf/report/colour_bar.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace skyleaf {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kMuted{110, 110, 110};
constexpr Rgb kFaint{190, 190, 190};
constexpr Rgb kNoValue{200, 200, 200};
constexpr double kTextPx = 14.0;
constexpr double kSmallPx = 11.0;  // compass letters and caption
constexpr double kTitlePx = 18.0;
constexpr int kPad = 16;
constexpr int kRoseRadius = 28;
constexpr double kMargin = 0.05;  // of the drawing area, kept free on each side

std::string describe(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void check_view(const PlantView& v) {
  if (!std::isfinite(v.azimuth_deg))
    throw InputError("plant view azimuth is " + describe(v.azimuth_deg));
  if (!(v.elevation_deg >= -90.0 && v.elevation_deg <= 90.0))
    throw InputError("plant view elevation " + describe(v.elevation_deg) +
                     " is outside [-90, 90] degrees");
  if (v.width < 200 || v.width > 16384 || v.height < 150 || v.height > 16384)
    throw InputError("plant view size " + std::to_string(v.width) + "x" +
                     std::to_string(v.height) + " is outside 200x150 to 16384x16384");
}

// Orthonormal camera frame: screen right, screen up, and toward the camera.
struct Camera {
  Vec3 right, up, toward;
  // Screen offset (x right, y down) of world direction d, in units of |d|.
  std::pair<double, double> screen(const Vec3& d) const {
    return {glm::dot(d, right), -glm::dot(d, up)};
  }
};

Camera make_camera(const PlantView& view) {
  const double az = deg_to_rad(view.azimuth_deg);
  const double el = deg_to_rad(view.elevation_deg);
  Camera c;
  c.toward = {std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el)};
  c.right = {-std::cos(az), std::sin(az), 0.0};  // horizontal, so defined even from above
  c.up = glm::cross(c.right, -c.toward);
  return c;
}


Rgb scaled(Rgb c, double s) {
  const auto ch = [s](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * s), 0L, 255L));
  };
  return {ch(c.r), ch(c.g), ch(c.b)};
}


void draw_arrow(Canvas& canvas, Point from, Point to, Rgb colour) {
  canvas.line(from, to, colour, 2.0);
  const double len = std::hypot(to.x - from.x, to.y - from.y);
  if (len < 1.0) return;
  const double ux = (to.x - from.x) / len, uy = (to.y - from.y) / len;
  for (const double side : {-1.0, 1.0}) {  // head: two strokes 30° off the shaft
    const double hx = -ux * 0.866 - side * uy * 0.5, hy = -uy * 0.866 + side * ux * 0.5;
    canvas.line(to, {to.x + 7.0 * hx, to.y + 7.0 * hy}, colour, 2.0);
  }
}

// Ground rose (the horizon circle as the camera sees it, an arrow to north and
// the four letters) and an "up" arrow, with the view angles underneath; (x, y)
// is the top-left of the block, kCompassWidth × kCompassHeight pixels.
constexpr int kCompassWidth = 2 * kRoseRadius + 28 + 44;
constexpr int kCompassHeight = 2 * kRoseRadius + 48;
void draw_compass(Canvas& canvas, double x, double y, const Camera& cam, const PlantView& view) {
  const Point c{x + 14 + kRoseRadius, y + 18 + kRoseRadius};
  const auto ground = [&](double az) {
    const auto [sx, sy] = cam.screen({std::sin(az), std::cos(az), 0.0});
    return Point{c.x + kRoseRadius * sx, c.y + kRoseRadius * sy};
  };
  std::vector<Point> rose;
  for (int i = 0; i <= 48; ++i) rose.push_back(ground(kTwoPi * i / 48.0));
  canvas.polyline(rose, kFaint);
  TextStyle letter;
  letter.size_px = kSmallPx;
  letter.halign = HAlign::kCentre;
  letter.valign = VAlign::kMiddle;
  const char* letters[4] = {"N", "E", "S", "W"};
  for (int i = 0; i < 4; ++i) {
    const double az = kHalfPi * i;
    const auto [sx, sy] = cam.screen({std::sin(az), std::cos(az), 0.0});
    const double len = std::hypot(sx, sy);
    if (len < 0.35) continue;  // points at or away from the camera: nothing to show
    if (i == 0) draw_arrow(canvas, c, {c.x + kRoseRadius * sx, c.y + kRoseRadius * sy}, kInk);
    letter.bold = i == 0;  // north stands out
    letter.size_px = i == 0 ? kTextPx : kSmallPx;
    letter.colour = i == 0 ? kInk : kMuted;
    const double off = kRoseRadius * len + 9.0;
    canvas.text({c.x + off * sx / len, c.y + off * sy / len}, letters[i], letter);
  }
  const double up = -cam.screen({0.0, 0.0, 1.0}).second;  // screen length of a vertical
  if (std::fabs(up) >= 0.35) {
    const double ux = c.x + kRoseRadius + 34, half = 0.8 * kRoseRadius * up;
    draw_arrow(canvas, {ux, c.y + half}, {ux, c.y - half}, kInk);
    letter.bold = false;
    letter.size_px = kSmallPx;
    letter.colour = kMuted;
    letter.valign = VAlign::kBaseline;
    canvas.text({ux, c.y - std::fabs(half) - 5.0}, "up", letter);
  }
  std::ostringstream caption;
  caption.precision(4);
  caption << "az " << wrap_degrees(view.azimuth_deg) << "\xC2\xB0 el " << view.elevation_deg << "\xC2\xB0";
  TextStyle small;
  small.size_px = kSmallPx;
  small.colour = kMuted;
  small.valign = VAlign::kBaseline;
  canvas.text({x, y + kCompassHeight}, caption.str(), small);
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

}  // namespace

PlantView parse_plant_view(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    return InputError(
        "bad plant view '" + text + "': " + why +
        "; expected comma-separated items: 'top', a side ('north', 'south', 'east', 'west', "
        "'ne', 'se', 'sw', 'nw'), 'az=<deg>', 'el=<deg>' (-90 to 90), 'width=<px>', "
        "'height=<px>', e.g. 'az=135,el=30' or 'south,el=10'");
  };
  std::string s;
  for (const char ch : text)
    if (!std::isspace(static_cast<unsigned char>(ch)))
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (s.empty()) throw fail("empty");
  static const std::pair<const char*, double> kSides[] = {
      {"north", 0}, {"n", 0}, {"ne", 45}, {"northeast", 45}, {"east", 90}, {"e", 90},
      {"se", 135}, {"southeast", 135}, {"south", 180}, {"s", 180}, {"sw", 225},
      {"southwest", 225}, {"west", 270}, {"w", 270}, {"nw", 315}, {"northwest", 315}};
  PlantView view;
  for (std::size_t start = 0; start <= s.size();) {
    const std::size_t comma = std::min(s.find(',', start), s.size());
    const std::string item = s.substr(start, comma - start);
    start = comma + 1;
    if (item.empty()) throw fail("empty item");
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) {
      std::string name = item;
      name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
      if (name == "top") {
        view.azimuth_deg = 180.0;
        view.elevation_deg = 90.0;
        continue;
      }
      const auto* side = std::find_if(std::begin(kSides), std::end(kSides),
                                      [&](const auto& p) { return name == p.first; });
      if (side == std::end(kSides)) throw fail("unknown item '" + item + "'");
      view.azimuth_deg = side->second;
      continue;
    }
    const std::string key = item.substr(0, eq);
    double v = 0.0;
    if (!parse_number(item.substr(eq + 1), v)) throw fail("'" + item + "' is not a number");
    if (key == "az" || key == "azimuth") {
      view.azimuth_deg = v;
    } else if (key == "el" || key == "elevation") {
      view.elevation_deg = v;
    } else if (key == "width" || key == "height") {
      if (v != std::floor(v) || std::fabs(v) > 1e6) throw fail("'" + item + "' is not a whole number");
      (key == "width" ? view.width : view.height) = static_cast<int>(v);
    } else {
      throw fail("unknown key '" + key + "'");
    }
  }
  try {
    check_view(view);
  } catch (const InputError& e) {
    throw fail(e.what());
  }
  return view;
}


Canvas render_plant(const Mesh& mesh, const std::vector<double>& triangle_values,
                    const PlantView& view, const PlantRenderStyle& style) {
  check_view(view);
  const std::size_t tri_count = mesh.triangle_count();
  SKYLEAF_CHECK_MSG(triangle_values.size() == tri_count,
                    triangle_values.size() << " values for " << tri_count << " triangles");
  SKYLEAF_CHECK_MSG(tri_count < 0xffffffffu, "too many triangles: " << tri_count);
  const std::size_t vertex_count = mesh.positions.size();

  // Colour scale over the finite values (> 0 on a log scale).
  double data_lo = std::numeric_limits<double>::infinity();
  double data_hi = -data_lo;
  std::size_t finite = 0;
  for (const double v : triangle_values) {
    if (!std::isfinite(v)) continue;
    ++finite;
    if (style.log_scale && !(v > 0.0)) continue;
    data_lo = std::min(data_lo, v);
    data_hi = std::max(data_hi, v);
  }
  const bool have_data = data_lo <= data_hi;
  const ColourScale scale = choose_colour_scale("plant render", style.log_scale, style.min_value, style.max_value, data_lo, data_hi, have_data);
  const bool any_missing = finite < tri_count;

  // Layout: title on top; plant on the left; on the right the colour bar with
  // tick labels and units, the "no value" swatch and the compass below it.
  const int W = view.width, H = view.height;
  const double title_px = fitting_title_px(style.title, kTitlePx, W - 2 * kPad);
  const int top = kPad + (style.title.empty() ? 0 : static_cast<int>(std::ceil(cap_height_px(title_px))) + 16);
  const int bar_top = top + 8;
  const int line = static_cast<int>(std::ceil(cap_height_px(kTextPx))) + 6;
  const int swatch_h = any_missing ? line + 12 : 0;
  const bool compass = H - kPad - kCompassHeight - 16 - swatch_h - bar_top >= 120;  // room for both?
  const int bar_bottom = H - kPad - swatch_h - (compass ? kCompassHeight + 16 : 0);
  const ColourBar bar = ColourBar::make(scale, 6, style.units, std::max(bar_bottom - bar_top, 40));
  const std::string missing_label = "no value";
  const double column = std::max({bar.width_px(), compass ? double{kCompassWidth} : 0.0,
                                  any_missing ? kColourBarStripPx + 8 + text_width_px(missing_label, kTextPx) : 0.0});
  const int bar_x = W - kPad - static_cast<int>(std::ceil(column));
  const double area_x0 = kPad, area_y0 = top;
  const double area_w = std::max(1, bar_x - 24 - kPad), area_h = std::max(1, H - kPad - top);

  // Project the triangles' corners and fit their extent into the drawing area.
  const Camera cam = make_camera(view);
  struct Extent {
    Vec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
  };
  const auto project = [&](const Vec3& p) {  // (right, up, toward) coordinates
    return Vec3{glm::dot(p, cam.right), glm::dot(p, cam.up), glm::dot(p, cam.toward)};
  };
  const auto usable = [](const Vec3& q) {  // finite, and far from overflowing
    return std::fabs(q.x) <= 1e30 && std::fabs(q.y) <= 1e30 && std::fabs(q.z) <= 1e30;
  };
  const Extent ext = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, tri_count, 8192), Extent{},
      [&](const tbb::blocked_range<std::size_t>& r, Extent e) {
        for (std::size_t t = r.begin(); t != r.end(); ++t)
          for (const std::uint32_t i : mesh.triangles[t]) {
            SKYLEAF_CHECK_MSG(i < vertex_count, "triangle " << t << " indexes missing position " << i);
            const Vec3 q = project(mesh.positions[i]);
            if (!usable(q)) continue;
            e.lo = glm::min(e.lo, q);
            e.hi = glm::max(e.hi, q);
          }
        return e;
      },
      [](Extent x, const Extent& y) {
        x.lo = glm::min(x.lo, y.lo);
        x.hi = glm::max(x.hi, y.hi);
        return x;
      });
  const double du = ext.hi.x - ext.lo.x, dv = ext.hi.y - ext.lo.y;
  double s = std::numeric_limits<double>::infinity();
  if (du > 0.0) s = std::min(s, area_w * (1.0 - 2.0 * kMargin) / du);
  if (dv > 0.0) s = std::min(s, area_h * (1.0 - 2.0 * kMargin) / dv);
  if (!std::isfinite(s)) s = 1.0;  // a single point, or nothing
  const double mid_u = 0.5 * (ext.lo.x + ext.hi.x), mid_v = 0.5 * (ext.lo.y + ext.hi.y);
  // Page position and depth (larger = nearer the camera) of every usable vertex.
  struct Vertex {
    Point p;
    double depth = 0.0;
    bool usable = false;
  };
  std::vector<Vertex> verts(vertex_count);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertex_count, 16384),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const Vec3 q = project(mesh.positions[i]);
                        if (!usable(q)) continue;  // its triangles are skipped
                        verts[i] = {{area_x0 + 0.5 * area_w + s * (q.x - mid_u),
                                     area_y0 + 0.5 * area_h - s * (q.y - mid_v)},
                                    q.z, true};
                      }
                    });

  // Painter's order: the farthest triangle (by its centroid) first, so the nearer
  // ones cover it, and vectors in SVG and PDF. Equal depths keep mesh order (the
  // later triangle on top), so the picture does not depend on scheduling.
  struct Drawable {
    double depth;
    std::uint32_t triangle;
    bool operator<(const Drawable& o) const { return depth < o.depth || (depth == o.depth && triangle < o.triangle); }
  };
  std::vector<Drawable> order;
  for (std::size_t t = 0; t < tri_count; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vertex &a = verts[tri[0]], &b = verts[tri[1]], &c = verts[tri[2]];
    if (!a.usable || !b.usable || !c.usable) continue;
    const double area = (b.p.x - a.p.x) * (c.p.y - a.p.y) - (b.p.y - a.p.y) * (c.p.x - a.p.x);
    if (!(std::fabs(area) > 1e-9)) continue;  // degenerate on screen (or seen edge-on)
    order.push_back({(a.depth + b.depth + c.depth) / 3.0, static_cast<std::uint32_t>(t)});
  }
  tbb::parallel_sort(order.begin(), order.end());  // a total order: the result is unique

  const auto colour_of = [&](std::size_t t) {
    const double v = triangle_values[t];
    const Rgb base = std::isfinite(v) ? colormap_viridis(scale.fraction(v)) : kNoValue;
    return scaled(base, 0.75 + 0.25 * std::fabs(glm::dot(triangle_normal(mesh, t), cam.toward)));
  };
  Canvas canvas(W, H, kWhite);
  for (const Drawable& d : order) {
    const auto& tri = mesh.triangles[d.triangle];
    canvas.fill_triangle(verts[tri[0]].p, verts[tri[1]].p, verts[tri[2]].p, colour_of(d.triangle));
  }

  TextStyle text;
  text.size_px = kTextPx;
  text.colour = kInk;
  canvas.title(style.title, title_px, kPad);
  std::string note;
  if (tri_count == 0) note = "empty mesh: no triangles to draw";
  else if (order.empty()) note = "nothing to draw: every triangle is degenerate or not finite";
  else if (finite == 0) note = "no values";
  else if (!have_data) note = "no values > 0";
  if (!note.empty()) {
    TextStyle muted = text;
    muted.colour = kMuted;
    muted.halign = HAlign::kCentre;
    muted.valign = VAlign::kMiddle;
    canvas.text({area_x0 + area_w / 2.0, area_y0 + area_h / 2.0}, note, muted);
  }

  draw_colour_bar(canvas, bar_x, bar_top, bar);
  double below = bar_top + bar.height_px + 16;
  if (any_missing) {
    canvas.fill_rect(bar_x, below, kColourBarStripPx, line, kNoValue);
    canvas.stroke_rect(bar_x - 0.5, below - 0.5, kColourBarStripPx + 1.0, line + 1.0, kInk);
    text.valign = VAlign::kMiddle;
    canvas.text({bar_x + kColourBarStripPx + 8.0, below + line / 2.0}, missing_label, text);
    below += line + 12;
  }
  if (compass) draw_compass(canvas, bar_x, std::max(below, static_cast<double>(H - kPad - kCompassHeight)), cam, view);
  return canvas;
}

}  // namespace skyleaf

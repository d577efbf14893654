#include "skyleaf/report/plant_render.h"

#include "skyleaf/report/colormap.h"
#include "skyleaf/report/colour_scale.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"
#include "skyleaf/report/plot.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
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
constexpr int kTextScale = 2;
constexpr int kPad = 16;
constexpr int kBarWidth = 24;
constexpr int kTickLength = 6;
constexpr int kRoseRadius = 28;
constexpr double kMargin = 0.05;  // of the drawing area, kept free on each side
constexpr int kSubBits = 8;       // sub-pixel precision of the rasterizer
constexpr std::int64_t kOne = std::int64_t{1} << kSubBits;
constexpr std::int64_t kHalf = kOne / 2;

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

// A projected vertex: fixed-point pixel coordinates (kSubBits fraction bits) and
// depth normalised to [0, 1], 1 nearest the camera. x = kNoVertex: not finite.
constexpr std::int32_t kNoVertex = std::numeric_limits<std::int32_t>::min();
struct Vertex {
  std::int32_t x = kNoVertex, y = 0;
  float depth = 0.0f;
};

// The z-buffer over the drawing area: (depth << 32) | (triangle + 1), 0 = empty.
// Taking the maximum keeps the nearest triangle, the later one on a tie.
struct Frame {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels [x0, x1) × [y0, y1)
  std::vector<std::atomic<std::uint64_t>> z;
  std::atomic<std::uint64_t>& at(int x, int y) {
    return z[static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(x1 - x0) +
             static_cast<std::size_t>(x - x0)];
  }
};

std::int64_t edge(const Vertex& p, const Vertex& q, std::int64_t sx, std::int64_t sy) {
  return (std::int64_t{q.x} - p.x) * (sy - p.y) - (std::int64_t{q.y} - p.y) * (sx - p.x);
}

// Pixels whose centre (i + ½ in pixel units) lies in [lo, hi] (fixed point).
int first_pixel(std::int64_t lo) { return lo <= kHalf ? 0 : static_cast<int>((lo - kHalf + kOne - 1) / kOne); }
int last_pixel(std::int64_t hi) { return hi < kHalf ? -1 : static_cast<int>((hi - kHalf) / kOne); }

// Draws one triangle into the z-buffer; false if it covers no pixel centre's box.
bool rasterize(Vertex a, Vertex b, Vertex c, std::uint32_t id, Frame& f) {
  if (a.x == kNoVertex || b.x == kNoVertex || c.x == kNoVertex) return false;
  std::int64_t area = edge(a, b, c.x, c.y);
  if (area == 0) return false;  // degenerate on screen (or seen edge-on)
  if (area < 0) {               // two-sided: orient every triangle the same way
    std::swap(b, c);
    area = -area;
  }
  const int px0 = std::max(f.x0, first_pixel(std::min({a.x, b.x, c.x})));
  const int px1 = std::min(f.x1 - 1, last_pixel(std::max({a.x, b.x, c.x})));
  const int py0 = std::max(f.y0, first_pixel(std::min({a.y, b.y, c.y})));
  const int py1 = std::min(f.y1 - 1, last_pixel(std::max({a.y, b.y, c.y})));
  if (px0 > px1 || py0 > py1) return false;

  // Edge functions, ≥ 0 inside. Top-left rule: a sample exactly on an edge
  // belongs to the triangle only if that edge is a top or a left edge, so two
  // triangles sharing an edge cover each of its samples exactly once.
  const Vertex* from[3] = {&b, &c, &a};  // edge k is opposite corner k
  const Vertex* to[3] = {&c, &a, &b};
  const std::int64_t sx = std::int64_t{px0} * kOne + kHalf;
  const std::int64_t sy = std::int64_t{py0} * kOne + kHalf;
  std::int64_t row[3], step_x[3], step_y[3];
  for (int k = 0; k < 3; ++k) {
    const std::int64_t dx = std::int64_t{to[k]->x} - from[k]->x;
    const std::int64_t dy = std::int64_t{to[k]->y} - from[k]->y;
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);
    row[k] = edge(*from[k], *to[k], sx, sy) - (top_left ? 0 : 1);
    step_x[k] = -dy * kOne;
    step_y[k] = dx * kOne;
  }
  const double inv_area = 1.0 / static_cast<double>(area);
  const double d0 = a.depth * inv_area, d1 = b.depth * inv_area, d2 = c.depth * inv_area;
  const std::uint64_t tag = std::uint64_t{id} + 1;
  for (int y = py0; y <= py1; ++y) {
    std::int64_t w0 = row[0], w1 = row[1], w2 = row[2];
    for (int x = px0; x <= px1; ++x) {
      if ((w0 | w1 | w2) >= 0) {
        const double d = std::clamp(static_cast<double>(w0) * d0 + static_cast<double>(w1) * d1 +
                                        static_cast<double>(w2) * d2, 0.0, 1.0);
        const std::uint64_t key = (static_cast<std::uint64_t>(d * 4294967295.0) << 32) | tag;
        std::atomic<std::uint64_t>& cell = f.at(x, y);
        std::uint64_t old = cell.load(std::memory_order_relaxed);
        while (key > old && !cell.compare_exchange_weak(old, key, std::memory_order_relaxed)) {
        }
      }
      w0 += step_x[0];
      w1 += step_x[1];
      w2 += step_x[2];
    }
    for (int k = 0; k < 3; ++k) row[k] += step_y[k];
  }
  return true;
}

Rgb scaled(Rgb c, double s) {
  const auto ch = [s](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * s), 0L, 255L));
  };
  return {ch(c.r), ch(c.g), ch(c.b)};
}

void draw_arrow(RgbImage& image, double x0, double y0, double x1, double y1, Rgb color) {
  const auto r = [](double v) { return static_cast<int>(std::lround(v)); };
  draw_line(image, r(x0), r(y0), r(x1), r(y1), color, 2);
  const double len = std::hypot(x1 - x0, y1 - y0);
  if (len < 1.0) return;
  const double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
  for (const double side : {-1.0, 1.0}) {  // head: two strokes 30° off the shaft
    const double hx = -ux * 0.866 - side * uy * 0.5, hy = -uy * 0.866 + side * ux * 0.5;
    draw_line(image, r(x1), r(y1), r(x1 + 7.0 * hx), r(y1 + 7.0 * hy), color, 2);
  }
}

// Ground rose (the horizon circle as the camera sees it, an arrow to north and
// the four letters) and an "up" arrow, with the view angles underneath; (x, y)
// is the top-left of the block, kCompassWidth × kCompassHeight pixels.
constexpr int kCompassWidth = 2 * kRoseRadius + 28 + 36;
constexpr int kCompassHeight = 2 * kRoseRadius + 48;
void draw_compass(RgbImage& image, int x, int y, const Camera& cam, const PlantView& view) {
  const double cx = x + 14 + kRoseRadius, cy = y + 18 + kRoseRadius;
  const auto ground = [&](double az) {
    const auto [sx, sy] = cam.screen({std::sin(az), std::cos(az), 0.0});
    return std::pair<double, double>{cx + kRoseRadius * sx, cy + kRoseRadius * sy};
  };
  for (int i = 0; i < 48; ++i) {
    const auto [ax, ay] = ground(kTwoPi * i / 48.0);
    const auto [bx, by] = ground(kTwoPi * (i + 1) / 48.0);
    draw_line(image, static_cast<int>(std::lround(ax)), static_cast<int>(std::lround(ay)),
              static_cast<int>(std::lround(bx)), static_cast<int>(std::lround(by)), kFaint);
  }
  const char* letters[4] = {"N", "E", "S", "W"};
  for (int i = 0; i < 4; ++i) {
    const double az = kHalfPi * i;
    const auto [sx, sy] = cam.screen({std::sin(az), std::cos(az), 0.0});
    const double len = std::hypot(sx, sy);
    if (len < 0.35) continue;  // points at or away from the camera: nothing to show
    if (i == 0) draw_arrow(image, cx, cy, cx + kRoseRadius * sx, cy + kRoseRadius * sy, kInk);
    const int scale = i == 0 ? 2 : 1;  // north stands out
    const double off = kRoseRadius * len + 5.0 + 4.0 * scale;
    draw_text(image, static_cast<int>(std::lround(cx + off * sx / len)) - 5 * scale / 2,
              static_cast<int>(std::lround(cy + off * sy / len)) - 7 * scale / 2, letters[i],
              i == 0 ? kInk : kMuted, scale);
  }
  const double up = -cam.screen({0.0, 0.0, 1.0}).second;  // screen length of a vertical
  if (std::fabs(up) >= 0.35) {
    const double ux = cx + kRoseRadius + 34, half = 0.8 * kRoseRadius * up;
    draw_arrow(image, ux, cy + half, ux, cy - half, kInk);
    draw_text(image, static_cast<int>(ux) - 5, static_cast<int>(cy - std::fabs(half)) - 13, "up",
              kMuted);
  }
  std::ostringstream caption;
  caption.precision(4);
  caption << "az " << wrap_degrees(view.azimuth_deg) << "\xC2\xB0 el " << view.elevation_deg
          << "\xC2\xB0";
  draw_text(image, x, y + kCompassHeight - text_height(1), caption.str(), kMuted);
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

RgbImage render_plant(const Mesh& mesh, const std::vector<double>& triangle_values,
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
  const std::vector<AxisTick> ticks =
      scale.log ? log_ticks(scale.lo, scale.hi, 6) : linear_ticks(scale.lo, scale.hi, 6);

  // Layout: title on top; plant on the left; on the right the colour bar with
  // tick labels and units, the "no value" swatch and the compass below it.
  const int W = view.width, H = view.height;
  const int line = text_height(kTextScale);
  const int title_scale = text_width(style.title, 3) <= W - 2 * kPad ? 3 : kTextScale;
  const int top = kPad + (style.title.empty() ? 0 : text_height(title_scale) + 14);
  const int bar_top = top + 8;
  const int swatch_h = any_missing ? line + 12 : 0;
  const bool compass = H - kPad - kCompassHeight - 16 - swatch_h - bar_top >= 120;  // room for both?
  const int bar_bottom = H - kPad - swatch_h - (compass ? kCompassHeight + 16 : 0);
  const int bar_h = std::max(bar_bottom - bar_top, 40);
  const int units_scale = text_width(style.units, kTextScale) <= bar_h ? kTextScale : 1;
  int label_w = 0;
  for (const AxisTick& t : ticks) label_w = std::max(label_w, text_width(t.label, kTextScale));
  const int units_w = style.units.empty() ? 0 : 12 + text_height(units_scale);
  const std::string missing_label = "no value";
  const int column = std::max({kBarWidth + kTickLength + 6 + label_w + units_w,
                               compass ? kCompassWidth : 0,
                               any_missing ? kBarWidth + 8 + text_width(missing_label, kTextScale) : 0});
  const int bar_x = W - kPad - column;

  Frame frame;
  frame.x0 = kPad;
  frame.y0 = top;
  frame.x1 = std::max(frame.x0 + 1, bar_x - 24);
  frame.y1 = std::max(frame.y0 + 1, H - kPad);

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
  const double area_w = frame.x1 - frame.x0, area_h = frame.y1 - frame.y0;
  const double du = ext.hi.x - ext.lo.x, dv = ext.hi.y - ext.lo.y, dd = ext.hi.z - ext.lo.z;
  double s = std::numeric_limits<double>::infinity();
  if (du > 0.0) s = std::min(s, area_w * (1.0 - 2.0 * kMargin) / du);
  if (dv > 0.0) s = std::min(s, area_h * (1.0 - 2.0 * kMargin) / dv);
  if (!std::isfinite(s)) s = 1.0;  // a single point, or nothing
  const double mid_u = 0.5 * (ext.lo.x + ext.hi.x), mid_v = 0.5 * (ext.lo.y + ext.hi.y);
  // Fixed point of a pixel coordinate that lies inside the image by construction.
  const auto fixed = [](double px) {
    return static_cast<std::int32_t>(std::clamp(px * kOne, 0.0, 16384.0 * kOne) + 0.5);
  };
  std::vector<Vertex> verts(vertex_count);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertex_count, 16384),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const Vec3 q = project(mesh.positions[i]);
                        if (!usable(q)) continue;  // its triangles are skipped
                        verts[i].x = fixed(frame.x0 + 0.5 * area_w + s * (q.x - mid_u));
                        verts[i].y = fixed(frame.y0 + 0.5 * area_h - s * (q.y - mid_v));
                        verts[i].depth = static_cast<float>(dd > 0.0 ? (q.z - ext.lo.z) / dd : 0.5);
                      }
                    });

  // Rasterize in parallel into the z-buffer, noting the (flat, shaded) colour
  // of every triangle that may show.
  const auto colour_of = [&](std::size_t t) {
    const double v = triangle_values[t];
    const Rgb base = std::isfinite(v) ? colormap_viridis(scale.fraction(v)) : kNoValue;
    return scaled(base, 0.75 + 0.25 * std::fabs(glm::dot(triangle_normal(mesh, t), cam.toward)));
  };
  std::vector<Rgb> colours(tri_count);
  frame.z = std::vector<std::atomic<std::uint64_t>>(
      static_cast<std::size_t>(frame.x1 - frame.x0) * static_cast<std::size_t>(frame.y1 - frame.y0));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tri_count, 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t t = r.begin(); t != r.end(); ++t) {
                        const auto& tri = mesh.triangles[t];
                        if (rasterize(verts[tri[0]], verts[tri[1]], verts[tri[2]],
                                      static_cast<std::uint32_t>(t), frame))
                          colours[t] = colour_of(t);
                      }
                    });

  // Resolve: the colour of the nearest triangle.
  RgbImage image = make_rgb_image(W, H, kWhite);
  std::atomic<std::size_t> drawn{0};
  tbb::parallel_for(frame.y0, frame.y1, [&](int y) {
    std::size_t count = 0;
    for (int x = frame.x0; x < frame.x1; ++x) {
      const std::uint64_t key = frame.at(x, y).load(std::memory_order_relaxed);
      if (key == 0) continue;
      image.set(x, y, colours[static_cast<std::size_t>(key & 0xffffffffu) - 1]);
      ++count;
    }
    drawn += count;
  });

  if (!style.title.empty())
    draw_text(image, W / 2 - text_width(style.title, title_scale) / 2, kPad, style.title, kInk,
              title_scale);
  std::string note;
  if (tri_count == 0) note = "empty mesh: no triangles to draw";
  else if (drawn == 0) note = "nothing to draw: every triangle is degenerate or not finite";
  else if (finite == 0) note = "no values";
  else if (!have_data) note = "no values > 0";
  if (!note.empty())
    draw_text(image, (frame.x0 + frame.x1) / 2 - text_width(note, kTextScale) / 2,
              (frame.y0 + frame.y1) / 2 - line / 2, note, kMuted, kTextScale);

  // Colour bar, highest value on top.
  for (int r = 0; r < bar_h; ++r)
    fill_rect(image, bar_x, bar_top + r, kBarWidth, 1,
              colormap_viridis(1.0 - static_cast<double>(r) / (bar_h - 1)));
  draw_rect(image, bar_x - 1, bar_top - 1, kBarWidth + 2, bar_h + 2, kInk);
  const int label_x = bar_x + kBarWidth + kTickLength + 6;
  for (const AxisTick& t : ticks) {
    const int y = bar_top + static_cast<int>(std::lround((1.0 - scale.fraction(t.value)) * (bar_h - 1)));
    draw_line(image, bar_x + kBarWidth, y, bar_x + kBarWidth + kTickLength, y, kInk);
    draw_text(image, label_x, y - 7 * kTextScale / 2, t.label, kInk, kTextScale);
  }
  if (!style.units.empty())
    draw_text_vertical(image, label_x + label_w + 12,
                       bar_top + bar_h / 2 - text_width(style.units, units_scale) / 2, style.units,
                       kInk, units_scale);
  int below = bar_top + bar_h + 16;
  if (any_missing) {
    fill_rect(image, bar_x, below, kBarWidth, line, kNoValue);
    draw_rect(image, bar_x - 1, below - 1, kBarWidth + 2, line + 2, kInk);
    draw_text(image, bar_x + kBarWidth + 8, below + 1, missing_label, kInk, kTextScale);
    below += line + 12;
  }
  if (compass) draw_compass(image, bar_x, std::max(below, H - kPad - kCompassHeight), cam, view);
  return image;
}

}  // namespace skyleaf

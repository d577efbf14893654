#include "skyleaf/report/plot.h"

#include "skyleaf/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace skyleaf {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kGrid{228, 228, 228};
constexpr Rgb kMuted{110, 110, 110};
constexpr Rgb kLegendBorder{170, 170, 170};
constexpr int kTextScale = 2;   // labels and ticks: 14-pixel capitals
constexpr int kTickLength = 6;  // pixels outside the frame
constexpr double kMarkerRadius = 3.5;
// Beyond this magnitude (or below its inverse on a log axis) a span of two
// values could overflow; such points are treated like non-finite ones.
constexpr double kMaxMagnitude = 1e300;

std::string printf_string(const char* format, int decimals, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, decimals, v);
  return buffer;
}

// "%.*e" output with the exponent shortened: 1.50e+07 → 1.50e7, 2e-05 → 2e-5.
std::string format_scientific(double v, int decimals) {
  std::string s = printf_string("%.*e", decimals, v);
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 1);
  const bool negative = !exponent.empty() && exponent[0] == '-';
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) exponent.erase(0, 1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

int floor_log10(double v) { return static_cast<int>(std::floor(std::log10(v) + 1e-9)); }

// Labels for multiples of `step`: all with the decimals that tell them apart,
// switching to scientific notation for very large or very small magnitudes.
std::vector<AxisTick> label_linear(double lo, double hi, double step, bool half_step) {
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  const double magnitude = std::max(std::fabs(lo), std::fabs(hi));
  const bool scientific = magnitude >= 1e6 || magnitude < 1e-3;
  const int extra = half_step ? 1 : 0;  // 2.5 × 10^k needs one more digit than 10^k
  const int fixed_decimals = std::max(0, -floor_log10(step) + extra);
  const int scientific_decimals = std::max(0, floor_log10(magnitude) - floor_log10(step) + extra);
  std::vector<AxisTick> ticks;
  for (double i = first; i <= last && ticks.size() < 100; i += 1.0) {
    double v = i * step;
    if (std::fabs(v) < step * 1e-9) v = 0.0;  // no "-0.00"
    AxisTick tick;
    tick.value = v;
    if (scientific)
      tick.label = v == 0.0 ? "0" : format_scientific(v, scientific_decimals);
    else
      tick.label = printf_string("%.*f", fixed_decimals, v);  // "0.00" beside "0.25"
    ticks.push_back(tick);
  }
  return ticks;
}

// Label of a log-axis tick m × 10^k with integer m.
std::string label_log(double v) {
  const int e = floor_log10(v);
  if (e >= -3 && e <= 4) return printf_string("%.*f", std::max(0, -e), v);
  return format_scientific(v, 0);
}

// An axis in drawing units: log10 of the data for a logarithmic axis.
struct Axis {
  bool log = false;
  double lo = 0.0;
  double hi = 1.0;

  std::vector<AxisTick> ticks(int target) const {
    return log ? log_ticks(std::pow(10.0, lo), std::pow(10.0, hi), target)
               : linear_ticks(lo, hi, target);
  }
  double unit(double data) const { return log ? std::log10(data) : data; }
  // Position of a data value between 0 (lo) and 1 (hi).
  double fraction(double data) const { return (unit(data) - lo) / (hi - lo); }
};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const Range& r) {
    lo = std::min(lo, r.lo);
    hi = std::max(hi, r.hi);
  }
  bool empty() const { return !(lo <= hi); }
};

Axis make_axis(const Range& r, bool log) {
  Axis a;
  a.log = log;
  if (r.empty()) return a;  // [0, 1], or one decade [1, 10] on a log axis
  a.lo = r.lo;
  a.hi = r.hi;
  const double span = a.hi - a.lo;
  if (span <= 1e-9 * std::max(std::fabs(a.lo), std::fabs(a.hi))) {
    // One value (or nearly): centre it in a range of sensible width.
    const double d = log ? 0.5 : (a.lo == 0.0 ? 1.0 : std::fabs(a.lo) * 0.1);
    a.lo -= d;
    a.hi += d;
  } else {
    a.lo -= 0.04 * span;  // keeps markers off the frame
    a.hi += 0.04 * span;
  }
  if (log) {  // 10^lo must stay a normal double for the tick chooser
    a.lo = std::max(a.lo, -305.0);
    a.hi = std::min(a.hi, 305.0);
  }
  return a;
}

bool drawable(double v, bool log) {
  if (log) return v >= 1.0 / kMaxMagnitude && v <= kMaxMagnitude;  // false for NaN
  return std::fabs(v) <= kMaxMagnitude;                            // false for NaN and ±inf
}

}  // namespace

std::vector<AxisTick> linear_ticks(double lo, double hi, int target_count) {
  SKYLEAF_CHECK_MSG(std::isfinite(lo) && std::isfinite(hi) && lo < hi && target_count >= 2,
                    "bad tick range [" << lo << ", " << hi << "] for " << target_count << " ticks");
  const double span = hi - lo;
  SKYLEAF_CHECK(std::isfinite(span));
  const int e0 = static_cast<int>(std::floor(std::log10(span / target_count)));
  double best_step = 0.0;
  bool best_half = false;
  double best_score = std::numeric_limits<double>::infinity();
  for (int e = e0 - 1; e <= e0 + 1; ++e)
    for (const double m : {1.0, 2.0, 2.5, 5.0}) {
      const double step = m * std::pow(10.0, e);
      const double count = std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9) + 1.0;
      // 2.5 steps are less round, so they must be clearly closer to the target;
      // on a tie the larger step (fewer, sparser labels) wins.
      double score = std::fabs(count - target_count) + (m == 2.5 ? 0.5 : 0.0);
      if (count < 2.0) score += 100.0;
      if (score <= best_score) {
        best_score = score;
        best_step = step;
        best_half = m == 2.5;
      }
    }
  return label_linear(lo, hi, best_step, best_half);
}

std::vector<AxisTick> log_ticks(double lo, double hi, int target_count) {
  SKYLEAF_CHECK_MSG(std::isfinite(lo) && std::isfinite(hi) && lo > 0.0 && lo < hi &&
                        target_count >= 2,
                    "bad log tick range [" << lo << ", " << hi << "]");
  const double l0 = std::log10(lo);
  const double l1 = std::log10(hi);
  const int d0 = static_cast<int>(std::ceil(l0 - 1e-9));
  const int d1 = static_cast<int>(std::floor(l1 + 1e-9));
  std::vector<AxisTick> ticks;
  if (d1 - d0 + 1 >= 3) {
    // Powers of ten, every stride-th one (aligned to multiples of stride).
    const int decades = d1 - d0 + 1;
    const int stride = std::max(1, static_cast<int>(std::ceil(decades / double(target_count))));
    const int start = static_cast<int>(std::ceil(d0 / double(stride))) * stride;
    for (int d = start; d <= d1; d += stride) {
      const double v = std::pow(10.0, d);
      ticks.push_back({v, label_log(v)});
    }
    return ticks;
  }
  // Less than three decades: 1-2-5 steps, then every integer mantissa.
  const std::vector<int> one_two_five = {1, 2, 5};
  const std::vector<int> all_digits = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  for (const std::vector<int>* mantissas : {&one_two_five, &all_digits}) {
    ticks.clear();
    for (int d = static_cast<int>(std::floor(l0)); d <= static_cast<int>(std::floor(l1)); ++d)
      for (const int m : *mantissas) {
        const double v = m * std::pow(10.0, d);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back({v, label_log(v)});
      }
    if (ticks.size() >= 3) return ticks;
  }
  return linear_ticks(lo, hi, target_count);  // less than a factor of ~1.5
}

RgbImage render_plot(const std::vector<PlotSeries>& series, const PlotStyle& style,
                     std::size_t* skipped_points) {
  SKYLEAF_CHECK_MSG(style.width >= 200 && style.width <= 16384 && style.height >= 150 &&
                        style.height <= 16384,
                    "bad plot size " << style.width << "x" << style.height);
  const bool one_to_one = style.one_to_one_line && style.log_x == style.log_y;

  // Ranges over the drawable points; every other point is counted as skipped.
  Range xr, yr;
  std::size_t skipped = 0;
  for (const PlotSeries& s : series) {
    SKYLEAF_CHECK_MSG(s.x.size() == s.y.size(), "plot series '" << s.label << "' has "
                                                  << s.x.size() << " x but " << s.y.size() << " y");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (drawable(s.x[i], style.log_x) && drawable(s.y[i], style.log_y)) {
        xr.add(style.log_x ? std::log10(s.x[i]) : s.x[i]);
        yr.add(style.log_y ? std::log10(s.y[i]) : s.y[i]);
      } else {
        ++skipped;
      }
    }
  }
  if (skipped_points != nullptr) *skipped_points = skipped;
  if (one_to_one) {
    xr.add(yr);
    yr = xr;
  }
  const Axis xa = make_axis(xr, style.log_x);
  const Axis ya = make_axis(yr, style.log_y);

  // Layout, from the outside in: title (and note) on top, x labels below, y
  // labels on the left; the frame takes what is left.
  const int w = style.width;
  const int h = style.height;
  const int title_scale = text_width(style.title, 3) <= w - 40 ? 3 : kTextScale;
  const int line = text_height(kTextScale);
  int top = 12;
  if (!style.title.empty()) top += text_height(title_scale) + 8;
  const int note_y = top;
  if (skipped > 0) top += line + 6;
  top += 8;
  const int bottom = 10 + kTickLength + 6 + line + (style.x_label.empty() ? 0 : 10 + line) + 10;
  const int py0 = top;
  const int py1 = std::max(py0 + 20, h - bottom);
  const std::vector<AxisTick> y_ticks = ya.ticks(std::clamp((py1 - py0) / 80, 3, 10));
  int y_label_width = 0;
  for (const AxisTick& t : y_ticks)
    y_label_width = std::max(y_label_width, text_width(t.label, kTextScale));
  const int y_title_x = 12;
  const int px0 =
      y_title_x + (style.y_label.empty() ? 0 : line + 12) + y_label_width + kTickLength + 6;
  const std::vector<AxisTick> x_ticks = xa.ticks(std::clamp((w - px0 - 24) / 110, 3, 10));
  const int last_half = x_ticks.empty() ? 0 : text_width(x_ticks.back().label, kTextScale) / 2;
  const int px1 = std::max(px0 + 20, w - std::max(24, last_half + 6));

  const auto to_x = [&](double v) {
    return static_cast<int>(std::lround(px0 + xa.fraction(v) * (px1 - px0)));
  };
  const auto to_y = [&](double v) {
    return static_cast<int>(std::lround(py1 - ya.fraction(v) * (py1 - py0)));
  };

  RgbImage image = make_rgb_image(w, h, kWhite);

  // Grid, then minor decade ticks, under everything else.
  for (const AxisTick& t : x_ticks) draw_line(image, to_x(t.value), py0, to_x(t.value), py1, kGrid);
  for (const AxisTick& t : y_ticks) draw_line(image, px0, to_y(t.value), px1, to_y(t.value), kGrid);
  for (const Axis* a : {&xa, &ya}) {
    if (!a->log || a->hi - a->lo > 8.0) continue;
    for (int d = static_cast<int>(std::floor(a->lo)); d <= static_cast<int>(std::ceil(a->hi)); ++d)
      for (int m = 2; m <= 9; ++m) {
        const double v = m * std::pow(10.0, d);
        const double f = a->fraction(v);
        if (f < 0.0 || f > 1.0) continue;
        if (a == &xa) draw_line(image, to_x(v), py1, to_x(v), py1 - 3, kInk);
        else draw_line(image, px0, to_y(v), px0 + 3, to_y(v), kInk);
      }
  }

  if (one_to_one) {
    const double lo = std::max(xa.lo, ya.lo);
    const double hi = std::min(xa.hi, ya.hi);
    const auto data = [&](double u) { return style.log_x ? std::pow(10.0, u) : u; };
    draw_dashed_line(image, to_x(data(lo)), to_y(data(lo)), to_x(data(hi)), to_y(data(hi)), kMuted,
                     10, 6, 2);
  }

  std::vector<std::pair<int, int>> drawn;  // marker centres, for placing the legend
  for (const PlotSeries& s : series) {
    bool have_previous = false;
    int qx = 0, qy = 0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], style.log_x) || !drawable(s.y[i], style.log_y)) {
        have_previous = false;  // a gap in the data is a gap in the line
        continue;
      }
      const int cx = to_x(s.x[i]);
      const int cy = to_y(s.y[i]);
      if (s.lines && have_previous) draw_line(image, qx, qy, cx, cy, s.color, 2);
      if (s.points) draw_circle_filled(image, cx, cy, kMarkerRadius, s.color);
      drawn.emplace_back(cx, cy);
      have_previous = true;
      qx = cx;
      qy = cy;
    }
  }

  // Frame, ticks and labels on top of the data.
  draw_rect(image, px0, py0, px1 - px0 + 1, py1 - py0 + 1, kInk);
  for (const AxisTick& t : x_ticks) {
    const int x = to_x(t.value);
    draw_line(image, x, py1 + 1, x, py1 + kTickLength, kInk);
    draw_text(image, x - text_width(t.label, kTextScale) / 2, py1 + kTickLength + 6, t.label, kInk,
              kTextScale);
  }
  for (const AxisTick& t : y_ticks) {
    const int y = to_y(t.value);
    draw_line(image, px0 - kTickLength, y, px0 - 1, y, kInk);
    draw_text(image, px0 - kTickLength - 6 - text_width(t.label, kTextScale),
              y - 7 * kTextScale / 2, t.label, kInk, kTextScale);
  }
  if (!style.x_label.empty())
    draw_text(image, (px0 + px1) / 2 - text_width(style.x_label, kTextScale) / 2,
              py1 + kTickLength + 6 + line + 10, style.x_label, kInk, kTextScale);
  if (!style.y_label.empty())
    draw_text_vertical(image, y_title_x,
                       (py0 + py1) / 2 - text_width(style.y_label, kTextScale) / 2, style.y_label,
                       kInk, kTextScale);
  if (!style.title.empty())
    draw_text(image, w / 2 - text_width(style.title, title_scale) / 2, 12, style.title, kInk,
              title_scale);
  if (skipped > 0) {
    const std::string why =
        style.log_x || style.log_y ? "not finite, or <= 0 on a log axis" : "not finite";
    const std::string note = std::to_string(skipped) + (skipped == 1 ? " point" : " points") +
                             " not drawn (" + why + ")";
    draw_text(image, w - 12 - text_width(note, kTextScale), note_y, note, kMuted, kTextScale);
  }

  // Legend: labelled series (and the 1:1 line) in a box in the corner of the
  // frame that hides the fewest points (top left on a tie).
  struct Entry {
    const PlotSeries* series;
    std::string label;
  };
  std::vector<Entry> entries;
  for (const PlotSeries& s : series)
    if (!s.label.empty()) entries.push_back({&s, s.label});
  if (one_to_one) entries.push_back({nullptr, "1:1"});
  if (!entries.empty()) {
    const int row = text_line_height(kTextScale);
    int label_width = 0;
    for (const Entry& e : entries)
      label_width = std::max(label_width, text_width(e.label, kTextScale));
    const int box_w = 10 + 30 + 8 + label_width + 10;
    const int box_h = static_cast<int>(entries.size()) * row + 10;
    const int left = px0 + 12;
    const int right = px1 - 12 - box_w;
    const int upper = py0 + 12;
    const int lower = py1 - 12 - box_h;
    int lx = left;
    int ly = upper;
    std::size_t fewest = std::numeric_limits<std::size_t>::max();
    for (const auto& [cx, cy] : {std::pair{left, upper}, std::pair{right, upper},
                                 std::pair{right, lower}, std::pair{left, lower}}) {
      const int margin = static_cast<int>(std::ceil(kMarkerRadius));
      std::size_t hidden = 0;
      for (const auto& [x, y] : drawn)
        hidden += x >= cx - margin && x <= cx + box_w + margin && y >= cy - margin &&
                  y <= cy + box_h + margin;
      if (hidden < fewest) {
        fewest = hidden;
        lx = cx;
        ly = cy;
      }
    }
    fill_rect(image, lx, ly, box_w, box_h, kWhite);
    draw_rect(image, lx, ly, box_w, box_h, kLegendBorder);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const int cy = ly + 6 + static_cast<int>(i) * row + 7 * kTextScale / 2;
      const PlotSeries* s = entries[i].series;
      if (s == nullptr) {
        draw_dashed_line(image, lx + 10, cy, lx + 40, cy, kMuted, 10, 6, 2);
      } else {
        if (s->lines) draw_line(image, lx + 10, cy, lx + 40, cy, s->color, 2);
        if (s->points) draw_circle_filled(image, lx + 25, cy, kMarkerRadius, s->color);
      }
      draw_text(image, lx + 48, cy - 7 * kTextScale / 2, entries[i].label, kInk, kTextScale);
    }
  }
  return image;
}

}  // namespace skyleaf

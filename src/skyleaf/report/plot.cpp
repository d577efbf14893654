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
constexpr double kLabelPx = 14.0;   // font size of tick and axis labels
constexpr double kTitlePx = 17.0;   // font size of the title (smaller if it would not fit)
constexpr double kTickLength = 6.0;  // pixels outside the frame
constexpr double kMarkerRadius = 3.5;
constexpr double kDataLinePx = 2.0;
constexpr double kDashPx = 10.0;  // the 1:1 line's dashes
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

Canvas render_plot(const std::vector<PlotSeries>& series, const PlotStyle& style,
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
  const double w = style.width;
  const double h = style.height;
  const double title_px = fitting_title_px(style.title, kTitlePx, w - 40.0);
  const double cap = cap_height_px(kLabelPx);
  double top = 14.0;
  if (!style.title.empty()) top += cap_height_px(title_px) + 12.0;
  const double note_y = top;
  if (skipped > 0) top += cap + 8.0;
  top += 10.0;
  const double bottom = 10.0 + kTickLength + 6.0 + cap + (style.x_label.empty() ? 0.0 : 14.0 + cap) + 12.0;
  const double py0 = std::round(top);
  const double py1 = std::max(py0 + 20.0, std::round(h - bottom));
  const std::vector<AxisTick> y_ticks = ya.ticks(std::clamp(static_cast<int>(py1 - py0) / 80, 3, 10));
  double y_label_width = 0.0;
  for (const AxisTick& t : y_ticks) y_label_width = std::max(y_label_width, text_width_px(t.label, kLabelPx));
  const double y_title_x = 12.0;
  const double px0 = std::round(y_title_x + (style.y_label.empty() ? 0.0 : cap + 16.0) + y_label_width +
                                kTickLength + 6.0);
  const std::vector<AxisTick> x_ticks = xa.ticks(std::clamp(static_cast<int>(w - px0 - 24.0) / 110, 3, 10));
  const double last_half = x_ticks.empty() ? 0.0 : text_width_px(x_ticks.back().label, kLabelPx) / 2.0;
  const double px1 = std::max(px0 + 20.0, std::round(w - std::max(24.0, last_half + 6.0)));

  const auto to_x = [&](double v) { return px0 + xa.fraction(v) * (px1 - px0); };
  const auto to_y = [&](double v) { return py1 - ya.fraction(v) * (py1 - py0); };
  // Hairlines on pixel centres stay one crisp pixel wide in the PNG.
  const auto crisp = [](double v) { return std::floor(v) + 0.5; };

  Canvas canvas(style.width, style.height, kWhite);
  TextStyle label;
  label.size_px = kLabelPx;
  label.colour = kInk;

  // Grid, then minor decade ticks, under everything else.
  for (const AxisTick& t : x_ticks)
    canvas.line({crisp(to_x(t.value)), py0}, {crisp(to_x(t.value)), py1}, kGrid);
  for (const AxisTick& t : y_ticks)
    canvas.line({px0, crisp(to_y(t.value))}, {px1, crisp(to_y(t.value))}, kGrid);
  for (const Axis* a : {&xa, &ya}) {
    if (!a->log || a->hi - a->lo > 8.0) continue;
    for (int d = static_cast<int>(std::floor(a->lo)); d <= static_cast<int>(std::ceil(a->hi)); ++d)
      for (int m = 2; m <= 9; ++m) {
        const double v = m * std::pow(10.0, d);
        const double f = a->fraction(v);
        if (f < 0.0 || f > 1.0) continue;
        if (a == &xa) canvas.line({crisp(to_x(v)), py1}, {crisp(to_x(v)), py1 - 4.0}, kInk);
        else canvas.line({px0, crisp(to_y(v))}, {px0 + 4.0, crisp(to_y(v))}, kInk);
      }
  }

  if (one_to_one) {
    const double lo = std::max(xa.lo, ya.lo);
    const double hi = std::min(xa.hi, ya.hi);
    const auto data = [&](double u) { return style.log_x ? std::pow(10.0, u) : u; };
    canvas.line({to_x(data(lo)), to_y(data(lo))}, {to_x(data(hi)), to_y(data(hi))}, kMuted, kDataLinePx, kDashPx);
  }

  std::vector<Point> drawn;  // marker centres, for placing the legend
  for (const PlotSeries& s : series) {
    std::vector<Point> run;  // the current unbroken stretch of line
    const auto flush = [&] {
      if (s.lines) canvas.polyline(run, s.color, kDataLinePx);
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], style.log_x) || !drawable(s.y[i], style.log_y)) {
        flush();  // a gap in the data is a gap in the line
        continue;
      }
      run.push_back({to_x(s.x[i]), to_y(s.y[i])});
    }
    flush();
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], style.log_x) || !drawable(s.y[i], style.log_y)) continue;
      const Point p{to_x(s.x[i]), to_y(s.y[i])};
      if (s.points) canvas.fill_circle(p, kMarkerRadius, s.color);
      drawn.push_back(p);
    }
  }

  // Frame, ticks and labels on top of the data.
  canvas.stroke_rect(px0 + 0.5, py0 + 0.5, px1 - px0, py1 - py0, kInk);
  label.halign = HAlign::kCentre;
  label.valign = VAlign::kTop;
  for (const AxisTick& t : x_ticks) {
    const double x = crisp(to_x(t.value));
    canvas.line({x, py1 + 1.0}, {x, py1 + 1.0 + kTickLength}, kInk);
    canvas.text({x, py1 + kTickLength + 6.0}, t.label, label);
  }
  label.halign = HAlign::kRight;
  label.valign = VAlign::kMiddle;
  for (const AxisTick& t : y_ticks) {
    const double y = crisp(to_y(t.value));
    canvas.line({px0 - kTickLength, y}, {px0, y}, kInk);
    canvas.text({px0 - kTickLength - 6.0, y}, t.label, label);
  }
  label.halign = HAlign::kCentre;
  label.valign = VAlign::kTop;
  if (!style.x_label.empty())
    canvas.text({(px0 + px1) / 2.0, py1 + kTickLength + 6.0 + cap + 14.0}, style.x_label, label);
  if (!style.y_label.empty()) {
    TextStyle upright = label;
    upright.valign = VAlign::kBaseline;
    upright.angle_deg = 90.0;  // reads bottom to top, the glyphs left of the anchor
    canvas.text({y_title_x + cap, (py0 + py1) / 2.0}, style.y_label, upright);
  }
  canvas.title(style.title, title_px, 14.0);
  if (skipped > 0) {
    const std::string why =
        style.log_x || style.log_y ? "not finite, or <= 0 on a log axis" : "not finite";
    const std::string note = std::to_string(skipped) + (skipped == 1 ? " point" : " points") +
                             " not drawn (" + why + ")";
    TextStyle muted = label;
    muted.halign = HAlign::kRight;
    muted.colour = kMuted;
    canvas.text({w - 12.0, note_y}, note, muted);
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
    const double row = std::round(kLabelPx * 1.4);
    double label_width = 0.0;
    for (const Entry& e : entries) label_width = std::max(label_width, text_width_px(e.label, kLabelPx));
    const double box_w = std::ceil(10.0 + 30.0 + 8.0 + label_width + 10.0);
    const double box_h = static_cast<double>(entries.size()) * row + 10.0;
    const double left = px0 + 12.0;
    const double right = px1 - 12.0 - box_w;
    const double upper = py0 + 12.0;
    const double lower = py1 - 12.0 - box_h;
    Point corner{left, upper};
    std::size_t fewest = std::numeric_limits<std::size_t>::max();
    for (const Point c : {Point{left, upper}, Point{right, upper}, Point{right, lower}, Point{left, lower}}) {
      const double margin = std::ceil(kMarkerRadius);
      std::size_t hidden = 0;
      for (const Point& p : drawn)
        hidden += p.x >= c.x - margin && p.x <= c.x + box_w + margin && p.y >= c.y - margin &&
                  p.y <= c.y + box_h + margin;
      if (hidden < fewest) {
        fewest = hidden;
        corner = c;
      }
    }
    canvas.fill_rect(corner.x, corner.y, box_w, box_h, kWhite);
    canvas.stroke_rect(corner.x + 0.5, corner.y + 0.5, box_w - 1.0, box_h - 1.0, kLegendBorder);
    TextStyle entry_label = label;
    entry_label.halign = HAlign::kLeft;
    entry_label.valign = VAlign::kMiddle;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const double cy = corner.y + 5.0 + (static_cast<double>(i) + 0.5) * row;
      const PlotSeries* s = entries[i].series;
      if (s == nullptr) {
        canvas.line({corner.x + 10.0, cy}, {corner.x + 40.0, cy}, kMuted, kDataLinePx, kDashPx);
      } else {
        if (s->lines) canvas.line({corner.x + 10.0, cy}, {corner.x + 40.0, cy}, s->color, kDataLinePx);
        if (s->points) canvas.fill_circle({corner.x + 25.0, cy}, kMarkerRadius, s->color);
      }
      canvas.text({corner.x + 48.0, cy}, entries[i].label, entry_label);
    }
  }
  return canvas;
}

}  // namespace skyleaf

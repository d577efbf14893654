#include "skyleaf/report/scalar_map.h"

#include "skyleaf/report/colormap.h"
#include "skyleaf/report/colour_scale.h"
#include "skyleaf/core/error.h"
#include "skyleaf/report/plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace skyleaf {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kNoValue{64, 64, 64};
constexpr Rgb kMuted{110, 110, 110};
constexpr int kTextScale = 2;
constexpr int kPad = 16;
constexpr int kBarWidth = 24;
constexpr int kMinBarHeight = 200;
constexpr int kTickLength = 6;
constexpr int kTargetSide = 512;  // magnify small fields to about this many pixels

}  // namespace

RgbImage render_scalar_map(const FloatImage& values, const std::vector<std::uint8_t>& mask,
                           const ScalarMapStyle& style) {
  const std::size_t count =
      static_cast<std::size_t>(values.width) * static_cast<std::size_t>(values.height);
  SKYLEAF_CHECK_MSG(values.width >= 0 && values.height >= 0 && values.channels >= 1 &&
                        values.pixels.size() == count * static_cast<std::size_t>(values.channels),
                    "malformed FloatImage " << values.width << "x" << values.height << "x"
                                            << values.channels);
  SKYLEAF_CHECK_MSG(mask.empty() || mask.size() == count,
                    "mask has " << mask.size() << " entries for " << count << " pixels");

  const auto value_at = [&](std::size_t i) {
    return static_cast<double>(values.pixels[i * static_cast<std::size_t>(values.channels)]);
  };
  const auto has_value = [&](std::size_t i) {
    return (mask.empty() || mask[i] != 0) && std::isfinite(value_at(i));
  };

  // Data range over the pixels that have a value (and are > 0 on a log scale).
  double data_lo = std::numeric_limits<double>::infinity();
  double data_hi = -std::numeric_limits<double>::infinity();
  std::size_t valued = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!has_value(i)) continue;
    ++valued;
    const double v = value_at(i);
    if (style.log_scale && !(v > 0.0)) continue;
    data_lo = std::min(data_lo, v);
    data_hi = std::max(data_hi, v);
  }
  const bool have_data = data_lo <= data_hi;
  const ColourScale scale = choose_colour_scale("scalar map", style.log_scale, style.min_value, style.max_value, data_lo, data_hi, have_data);
  std::string note;
  if (valued == 0) note = "no values";
  else if (!have_data) note = "no values > 0";

  const std::vector<AxisTick> ticks =
      scale.log ? log_ticks(scale.lo, scale.hi, 5) : linear_ticks(scale.lo, scale.hi, 5);
  int label_width = 0;
  for (const AxisTick& t : ticks)
    label_width = std::max(label_width, text_width(t.label, kTextScale));

  // Layout: title; map | bar | tick labels | units (upright beside the bar when
  // they fit its height); then footer lines: the note, and units too long to fit.
  const int longer = std::max(values.width, values.height);
  const int zoom = longer == 0 ? 1 : std::clamp(kTargetSide / longer, 1, 16);
  const int map_w = values.width * zoom;
  const int map_h = values.height * zoom;
  const int line = text_height(kTextScale);
  const int top = kPad + (style.title.empty() ? 0 : line + 12);
  const int bar_h = std::max(map_h, kMinBarHeight);
  const int bar_x = kPad + map_w + (map_w > 0 ? 24 : 0);
  const int label_x = bar_x + kBarWidth + kTickLength + 6;
  const int units_x = label_x + label_width + 14;
  const bool units_beside = text_width(style.units, kTextScale) <= bar_h;
  std::vector<std::string> footer;
  if (!note.empty()) footer.push_back(note);
  if (!units_beside) footer.push_back("units: " + style.units);
  int width = units_x + (style.units.empty() || !units_beside ? 0 : line) + kPad;
  width = std::max(width, 2 * kPad + text_width(style.title, kTextScale));
  for (const std::string& f : footer) width = std::max(width, 2 * kPad + text_width(f, kTextScale));
  const int footer_y = top + bar_h + 10;
  const int height =
      top + bar_h + kPad + static_cast<int>(footer.size()) * text_line_height(kTextScale) + 4;

  RgbImage image = make_rgb_image(width, height, kWhite);
  if (!style.title.empty())
    draw_text(image, width / 2 - text_width(style.title, kTextScale) / 2, kPad, style.title, kInk,
              kTextScale);

  for (int y = 0; y < values.height; ++y)
    for (int x = 0; x < values.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(values.width) +
                            static_cast<std::size_t>(x);
      const Rgb c = has_value(i) ? colormap_viridis(scale.fraction(value_at(i))) : kNoValue;
      fill_rect(image, kPad + x * zoom, top + y * zoom, zoom, zoom, c);
    }

  // Colour bar, highest value on top, with ticks at the round values.
  for (int r = 0; r < bar_h; ++r) {
    const double f = 1.0 - static_cast<double>(r) / (bar_h - 1);
    fill_rect(image, bar_x, top + r, kBarWidth, 1, colormap_viridis(f));
  }
  draw_rect(image, bar_x - 1, top - 1, kBarWidth + 2, bar_h + 2, kInk);
  for (const AxisTick& t : ticks) {
    const double from_top = (1.0 - scale.fraction(t.value)) * (bar_h - 1);
    const int y = top + static_cast<int>(std::lround(from_top));
    draw_line(image, bar_x + kBarWidth, y, bar_x + kBarWidth + kTickLength, y, kInk);
    draw_text(image, label_x, y - 7 * kTextScale / 2, t.label, kInk, kTextScale);
  }
  if (!style.units.empty() && units_beside)
    draw_text_vertical(image, units_x, top + bar_h / 2 - text_width(style.units, kTextScale) / 2,
                       style.units, kInk, kTextScale);
  for (std::size_t i = 0; i < footer.size(); ++i)
    draw_text(image, kPad, footer_y + static_cast<int>(i) * text_line_height(kTextScale), footer[i],
              footer[i] == note ? kMuted : kInk, kTextScale);
  return image;
}

}  // namespace skyleaf

#include "skyleaf/report/colour_bar.h"

#include "skyleaf/core/error.h"
#include "skyleaf/report/colormap.h"

#include <algorithm>
#include <cmath>

namespace skyleaf {
namespace {

constexpr Rgb kInk{20, 20, 20};
constexpr double kTickLength = 6.0;
constexpr double kLabelGap = 6.0;   // between a tick and its label
constexpr double kUnitsGap = 12.0;  // between the widest label and the units

double label_width(const ColourBar& bar) {
  double w = 0.0;
  for (const AxisTick& t : bar.ticks) w = std::max(w, text_width_px(t.label, kColourBarLabelPx));
  return w;
}

}  // namespace

ColourBar ColourBar::make(const ColourScale& scale, int target_count, const std::string& units, int height_px) {
  ColourBar bar;
  bar.scale = scale;
  bar.ticks = scale.log ? log_ticks(scale.lo, scale.hi, target_count) : linear_ticks(scale.lo, scale.hi, target_count);
  bar.units = units;
  bar.height_px = height_px;
  return bar;
}

bool ColourBar::units_fit() const { return text_width_px(units, kColourBarLabelPx) <= height_px; }

double ColourBar::width_px() const {
  const double labels = kColourBarStripPx + kTickLength + kLabelGap + label_width(*this);
  if (units.empty() || !units_fit()) return labels;
  return labels + kUnitsGap + cap_height_px(kColourBarLabelPx) + 4.0;  // + descenders
}

void draw_colour_bar(Canvas& canvas, double x, double y, const ColourBar& bar) {
  SKYLEAF_CHECK_MSG(bar.height_px >= 2, "colour bar of " << bar.height_px << " pixels");
  RgbImage strip = make_rgb_image(kColourBarStripPx, bar.height_px);
  for (int r = 0; r < bar.height_px; ++r) {
    const Rgb c = colormap_viridis(1.0 - static_cast<double>(r) / (bar.height_px - 1));
    for (int col = 0; col < kColourBarStripPx; ++col) strip.set(col, r, c);
  }
  canvas.image(strip, x, y);
  canvas.stroke_rect(x - 0.5, y - 0.5, kColourBarStripPx + 1.0, bar.height_px + 1.0, kInk);
  TextStyle label;
  label.size_px = kColourBarLabelPx;
  label.valign = VAlign::kMiddle;
  const double label_x = x + kColourBarStripPx + kTickLength + kLabelGap;
  for (const AxisTick& t : bar.ticks) {
    // Row r of the strip holds fraction 1 − r/(h−1); its centre is at y + r + ½.
    const double ty = y + std::round((1.0 - bar.scale.fraction(t.value)) * (bar.height_px - 1)) + 0.5;
    canvas.line({x + kColourBarStripPx, ty}, {x + kColourBarStripPx + kTickLength, ty}, kInk);
    canvas.text({label_x, ty}, t.label, label);
  }
  if (!bar.units.empty() && bar.units_fit()) {
    TextStyle upright = label;
    upright.halign = HAlign::kCentre;
    upright.valign = VAlign::kBaseline;
    upright.angle_deg = 90.0;  // reads bottom to top; the glyphs stand left of the anchor
    canvas.text({label_x + label_width(bar) + kUnitsGap + cap_height_px(kColourBarLabelPx), y + bar.height_px / 2.0},
                bar.units, upright);
  }
}

}  // namespace skyleaf

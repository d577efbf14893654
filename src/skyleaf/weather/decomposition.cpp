#include "skyleaf/weather/decomposition.h"

#include "skyleaf/core/math.h"

#include <algorithm>
#include <cmath>

namespace skyleaf {

Decomposition erbs_decomposition(double ghi, double zenith_rad, double extraterrestrial) {
  Decomposition d;
  const double cos_z = std::cos(zenith_rad);
  d.clearness_index = std::clamp(ghi / (extraterrestrial * std::max(cos_z, 0.065)), 0.0, 1.0);
  const double kt = d.clearness_index;
  double fraction = 1.0 - 0.09 * kt;
  if (kt > 0.22 && kt <= 0.8)
    fraction = 0.9511 - 0.1604 * kt + 4.388 * kt * kt - 16.638 * kt * kt * kt + 12.336 * kt * kt * kt * kt;
  else if (kt > 0.8)
    fraction = 0.165;
  d.dhi_w_m2 = fraction * ghi;
  d.dni_w_m2 = (ghi - d.dhi_w_m2) / cos_z;
  if (rad_to_deg(zenith_rad) > 87.0 || ghi < 0.0 || !(d.dni_w_m2 >= 0.0)) {
    d.dni_w_m2 = 0.0;
    d.dhi_w_m2 = ghi;  // closure: all of GHI is diffuse
  } else if (d.dni_w_m2 > extraterrestrial) {
    // Near the horizon 1/cos z can ask for more beam than arrives above the
    // atmosphere: the beam is held at E0 and the rest of GHI is diffuse (closure kept).
    d.dni_w_m2 = extraterrestrial;
    d.dhi_w_m2 = ghi - extraterrestrial * cos_z;
  }
  return d;
}

}  // namespace skyleaf

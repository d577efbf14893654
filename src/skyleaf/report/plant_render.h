#pragma once
/// False-colour pictures of a plant: every triangle flat-coloured in viridis by
/// a per-triangle value (the light it receives, say), lightly shaded so the shape
/// reads, beside a labelled colour bar — so a person can look instead of read.
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/report/canvas.h"

#include <limits>
#include <string>
#include <vector>

namespace skyleaf {

/// Where the (orthographic) camera sits, and the image size.
struct PlantView {
  /// Direction from the plant to the camera, degrees clockwise from north: 135 =
  /// the camera in the south-east, looking north-west. Any finite value (wrapped).
  double azimuth_deg = 135.0;
  /// Camera height above the horizon, degrees in [−90, 90]: 0 = a side view,
  /// 90 = from straight above (then the azimuth still turns the picture: 180 puts
  /// north up and east right), negative = from below.
  double elevation_deg = 30.0;
  int width = 900;   ///< whole page, pixels, 200–16384
  int height = 700;  ///< whole page, pixels, 150–16384
};

/// Parses a view: comma-separated items applied left to right, each a name or
/// key=value (case-insensitive, spaces ignored).
///   top                            from above, north up (az=180, el=90)
///   north, south, east, west,
///   ne, se, sw, nw                 the camera on that side (elevation unchanged, 30 by default)
///   az=<deg> / azimuth=<deg>       elevation el=<deg> / elevation=<deg>
///   width=<px>, height=<px>
/// e.g. "az=135,el=30", "south", "south,el=0", "top,width=1200". Anything else,
/// and values out of range, throw InputError listing the accepted forms.
PlantView parse_plant_view(const std::string& text);

/// How to colour and label the picture (as ScalarMapStyle).
struct PlantRenderStyle {
  std::string title;       ///< drawn centred on top; empty = none
  std::string units;       ///< beside the colour bar, e.g. "MJ/m²"
  bool log_scale = false;  ///< colour by log10 of the value; values ≤ 0 get the lowest colour
  /// Value of the lowest colour; NaN = the smallest value present (the smallest
  /// positive one on a log scale). Must be > 0 on a log scale.
  double min_value = std::numeric_limits<double>::quiet_NaN();
  /// Value of the highest colour; NaN = the largest value present.
  double max_value = std::numeric_limits<double>::quiet_NaN();
};

/// Renders `mesh` as seen from `view`: an orthographic projection fitted (with a
/// margin) into the area left of the colour bar, each triangle a vector polygon
/// drawn far to near (painter's order by the depth of its centroid), each triangle in the viridis colour of its value times a Lambert
/// factor 0.75 + 0.25·|n·v| (n its normal, v the view direction; both faces lit,
/// so a triangle seen head-on has exactly its colour-map colour). NaN and other
/// non-finite values (non-receivers) are drawn light grey (200, 200, 200) under
/// the same shading. White background, title on top, colour bar with round ticks
/// and the units on the right, a compass (ground rose with N, and an "up" arrow)
/// and the view angles in the bottom-left corner.
/// Adjacent triangles leave no gaps in a PNG (crisp edges sampled at pixel
/// centres); degenerate triangles and triangles with a non-finite corner are
/// skipped; an empty mesh gives the frame with a note. Ties in depth go to the
/// later triangle, so the picture does not depend on scheduling.
/// `triangle_values` must have one entry per triangle and the triangles must
/// index existing positions (else std::logic_error: a bug). A view out of range,
/// a non-finite limit, a limit ≤ 0 on a log scale or min_value ≥ max_value throw
/// InputError.
Canvas render_plant(const Mesh& mesh, const std::vector<double>& triangle_values,
                    const PlantView& view, const PlantRenderStyle& style);

}  // namespace skyleaf

#include "skyleaf/score/sun_clusters.h"

#include "skyleaf/core/error.h"
#include "skyleaf/sky/hemisphere.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace skyleaf {

namespace {

// The largest angle, in degrees, between a face's centre direction and its corners,
// over the faces of the p-face subdivision: no point of a face lies farther.
double largest_cell_radius_deg(const std::vector<Vec3>& centres, const std::vector<SphericalTriangle>& faces) {
  double worst = 0.0;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (const Vec3& v : faces[i].corner) worst = std::max(worst, safe_acos(glm::dot(centres[i], v)));
  return rad_to_deg(worst);
}

}  // namespace

SunClusters::SunClusters(double merge_deg) : merge_deg_(merge_deg) {
  if (!(merge_deg >= 0.0 && merge_deg <= 10.0)) {
    std::ostringstream os;
    os << "--sun-merge " << merge_deg << " degrees is outside [0, 10]";
    throw InputError(os.str());
  }
  if (merge_deg == 0.0) return;
  for (int p = 4; p <= kMaxLightCount; p *= 4) {
    const std::vector<SphericalTriangle> faces = hemisphere_faces(p);
    std::vector<Vec3> centres;
    for (const SphericalTriangle& f : faces) centres.push_back(centroid_direction(f));
    const double radius = largest_cell_radius_deg(centres, faces);
    if (radius <= merge_deg) {
      grid_faces_ = p;
      cell_radius_deg_ = radius;
      centre_ = std::move(centres);
      return;
    }
  }
}

std::size_t SunClusters::assign(const Vec3& sun) {
  const std::size_t fresh = representative_.size();
  const int face = grid_faces_ > 0 ? find_face(grid_faces_, sun) : -1;
  if (face < 0) {
    representative_.push_back(sun);
    return fresh;
  }
  const auto [it, inserted] = cluster_of_face_.emplace(face, fresh);
  if (!inserted) return it->second;
  representative_.push_back(centre_[static_cast<std::size_t>(face)]);
  return fresh;
}

}  // namespace skyleaf

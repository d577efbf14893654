#pragma once
/// The quadrature nodes of every face of the p-face hemisphere, made once per basis, so
/// that a weather step's face moments are radiance evaluations over fixed nodes,
///   M_k = Σ_{i in face k} L(ω_i) ω_i Δω_i,
/// the same nodes and the same sums as sky_face_lights' moment rule, without
/// subdividing the hemisphere again for each of a year's thousands of skies.
#include "skyleaf/sky/face_quadrature.h"
#include "skyleaf/sky/sky_radiance.h"

#include <cstdint>
#include <vector>

namespace skyleaf {

struct FaceNodes {
  int faces = 0;
  int sub_levels = 0;  ///< each face split this many times (face_quadrature.h)
  int per_face = 0;    ///< nodes_per_face(sub_levels)
  std::vector<QuadratureNode> nodes;  ///< face-major: face k's at [k·per_face, (k + 1)·per_face)
  /// The nodes' distinct heights z (bit for bit: the subdivision's symmetry gives 7 168
  /// nodes 1 085 of them) and each node's: a gradation is taken once per height.
  std::vector<double> ring_z;
  std::vector<uint32_t> ring_of_node;
};

/// The nodes of the p faces (p = 4^k, 4 … 65536) at `sub_levels` (≥ 0).
FaceNodes face_nodes(int faces, int sub_levels);

/// M_k of `radiance` for every face into `moments` (resized to the face count), each
/// summed in node order as sky_face_lights sums it. One thread: a step's faces are few
/// next to the steps a season runs in parallel.
void face_moments(const FaceNodes& nodes, const SkyRadiance& radiance, std::vector<Vec3>& moments);

}  // namespace skyleaf

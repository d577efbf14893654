#pragma once
/// Procedural test plants: deterministic (seeded) meshes in ENU metres, z = 0 the ground,
/// one `Leaf` per organ.
///
/// Naming: every leaf blade is a receiver named "leaf_<k>" (k zero-padded, ≥ 3 digits);
/// the other organs are non-receivers named "stem", "petiole_<k>" or "branch_<k>", so a
/// receiver regex `leaf.*` selects exactly the blades. Canopies of plant copies insert
/// the copy number after the first word: "leaf_<copy>_<k>", "stem_<copy>",
/// "branch_<copy>_<k>". Blades are single-sided open sheets, front face (counter-clockwise)
/// on the upper (adaxial) side, i.e. up-ish or outward; stems and branches are closed
/// tubes facing outward. Organs are contiguous in triangle order, and
/// `triangle_source_face` is the triangle index — the face order `write_obj` writes.
///
/// The same parameters give the same mesh bit for bit: the random numbers come from
/// std::mt19937_64 with hand-written distributions (no <random> distributions), consumed
/// in a fixed order. Invalid parameters throw InputError naming the field.
#include "skyleaf/mesh/mesh.h"

#include <cstddef>
#include <cstdint>

namespace skyleaf {

/// An Arabidopsis-like rosette: spoon-shaped (spatulate) leaves on short flat petioles in
/// a golden-angle spiral, older leaves longer and flatter, younger ones shorter and
/// steeper, all slightly curled upward. With the defaults about 14 cm across and 3.7 cm tall,
/// 16 blades + 16 petioles, 2592 triangles.
///
/// Leaf k (k = 0 the oldest) has length L_k = leaf_length·(1 − (1 − youngest_scale)·a)·(1 + j),
/// a = k/(leaf_count − 1), j uniform in ±size_jitter. Its midrib is a circular arc in
/// the vertical plane of its azimuth, starting at elevation lerp(oldest_elevation_deg,
/// youngest_elevation_deg, a) and turning up by curl_deg over L_k. The first
/// petiole_fraction·L_k is a petiole strip of width petiole_width ("petiole_<k>"); the
/// rest, length B = (1 − petiole_fraction)·L_k, is the blade ("leaf_<k>"), flat across,
/// of half-width (W/2)·f(u) at u = arc length / B, f(u) = u·√(1 − u) / f_max,
/// f_max = (2/3)·√(1/3), W = blade_width_ratio·B — so its one-sided area is
/// W·B·(4/15)/f_max ≈ 0.6928·W·B (the mesh, a polygon inscribed in it, is slightly less).
struct RosetteParams {
  int leaf_count = 16;                 ///< leaves, 1–64
  double leaf_length = 0.085;          ///< m, petiole + blade along the midrib, oldest leaf
  double youngest_scale = 0.4;         ///< length of the youngest leaf / the oldest's, (0, 1]
  double petiole_fraction = 0.3;       ///< petiole share of a leaf's length, [0, 0.9]
  double blade_width_ratio = 0.5;      ///< widest blade width / blade length, (0, 2]
  double petiole_width = 0.002;        ///< m, > 0
  double oldest_elevation_deg = 8.0;   ///< initial midrib angle above the horizontal, [0, 80]
  double youngest_elevation_deg = 40.0;  ///< the same for the youngest leaf, [0, 80]
  double curl_deg = 20.0;              ///< upward turn of the midrib from base to tip, [−60, 60]
  double divergence_deg = 137.50776405003785;  ///< azimuth step between leaves (golden angle)
  double first_azimuth_deg = 0.0;      ///< azimuth of leaf 0, clockwise from north
  double azimuth_jitter_deg = 6.0;     ///< ± uniform jitter of each azimuth, ≥ 0
  double elevation_jitter_deg = 4.0;   ///< ± uniform jitter of each elevation, ≥ 0
  double size_jitter = 0.08;           ///< ± uniform relative jitter of each length, [0, 0.5)
  double apex_height = 0.004;          ///< m, how much higher the youngest leaf's base is than the oldest's, ≥ 0
  int blade_segments = 14;             ///< blade rows along the midrib, 2–200
  int blade_columns = 6;               ///< blade columns across, 1–100
  int petiole_segments = 3;            ///< petiole rows, 1–100 (1 column)
  uint64_t seed = 1;
};

/// A maize-like plant: a tapered closed stem ("stem") and long strap leaves alternating
/// on opposite sides (distichous), each rising from the stem, arching and drooping, its
/// width tapering to a pointed tip, with a V-shaped midrib channel and a slight twist.
/// About 1.8 m tall, 10–20 k triangles with the defaults.
///
/// Leaf k (0 = lowest) sits at height first_leaf_height + (last_leaf_height −
/// first_leaf_height)·(k/(n − 1))^0.85 (n = leaf_count), points to azimuth
/// first_azimuth_deg + 180°·k (± jitter), has length max_leaf_length·(0.4 + 0.6·g(x)),
/// g(x) = exp(−((x − 0.6)/0.33)²), x = (k + 0.5)/n (longest around the ear) and widest
/// width max_leaf_width·(0.65 + 0.35·g(x)) (length, width and droop each ± size_jitter).
/// Its midrib leaves the stem at an elevation linear in k from bottom_elevation_deg
/// (lowest leaf) to top_elevation_deg and bends down by droop·(s/L)^1.6 at arc length s,
/// the droop linear from bottom_droop_deg to top_droop_deg — but never so far that the
/// leaf comes within 2 cm of the ground (the droop is reduced until it clears).
struct MaizeParams {
  int leaf_count = 12;                ///< leaves, 1–40
  double stem_height = 1.6;           ///< m, the stem from z = 0 (tassel not modelled), > 0
  double stem_base_radius = 0.012;    ///< m, > 0
  double stem_top_radius = 0.007;     ///< m, > 0
  double first_leaf_height = 0.15;    ///< m, insertion of the lowest leaf, (0, stem_height]
  double last_leaf_height = 1.45;     ///< m, insertion of the highest leaf, [first, stem_height]
  double max_leaf_length = 0.95;      ///< m, along the midrib, > 0
  double max_leaf_width = 0.095;      ///< m, > 0
  double bottom_elevation_deg = 35.0;  ///< midrib angle above horizontal at the stem, lowest leaf, [0, 89]
  double top_elevation_deg = 65.0;    ///< the same for the highest leaf, [0, 89]
  double bottom_droop_deg = 110.0;    ///< total downward bend of the lowest leaf, [0, 180]
  double top_droop_deg = 55.0;        ///< total downward bend of the highest leaf, [0, 180]
  double twist_deg = 25.0;            ///< rotation of the blade about the midrib, base to tip (sign random per leaf)
  double fold_deg = 12.0;             ///< each half of the blade lifted by this about the midrib, [0, 60]
  double first_azimuth_deg = 0.0;     ///< azimuth of leaf 0, clockwise from north
  double azimuth_jitter_deg = 12.0;   ///< ± uniform, ≥ 0
  double elevation_jitter_deg = 5.0;  ///< ± uniform, ≥ 0
  double size_jitter = 0.06;          ///< ± uniform relative jitter of length, width and droop, [0, 0.5)
  int leaf_segments = 60;             ///< rows along each leaf, 2–1000
  int leaf_columns = 10;              ///< columns across each leaf, even, 2–100
  int stem_sides = 12;                ///< 3–64
  int stem_segments = 32;             ///< 1–1000
  uint64_t seed = 1;
};

/// A small broadleaf shrub: a trunk splitting into main_branches branches, each branch
/// bearing two laterals and a leader, `levels` deep; leaves on the last two levels. The
/// woody parts are closed hexagonal prisms ("branch_<k>", branch_000 the trunk); the
/// leaves are small elliptic blades (about 97 % of the ellipse's π·L·W/4, being polygons
/// inscribed in it). The branch skeleton is scaled so that its top is at height −
/// leaf_length/2; the leaves reach a few cm around that. With the defaults: 540 leaves,
/// about 35 k triangles, 0.8 m tall, 0.9 m across.
struct ShrubParams {
  double height = 0.8;                ///< m, approximate total height, > 0
  int main_branches = 5;              ///< branches from the top of the trunk, 1–12
  int levels = 4;                     ///< branching levels above the trunk, 2–6
  int leaves_per_twig = 3;            ///< leaves on each branch of the last two levels, 1–20
  double trunk_radius = 0.012;        ///< m, > 0 (children: 0.7 × parent)
  double leaf_length = 0.05;          ///< m, > 0
  double leaf_width = 0.025;          ///< m, > 0
  double leaf_droop_deg = 20.0;       ///< downward bend of each midrib, [0, 90]
  double leaf_fold_deg = 10.0;        ///< V fold of each blade, [0, 60]
  double size_jitter = 0.15;          ///< ± uniform relative jitter of leaf size, [0, 0.5)
  int leaf_segments = 8;              ///< rows along each leaf, 2–100
  int leaf_columns = 4;               ///< columns across each leaf, 1–100
  int branch_sides = 6;               ///< 3–32
  uint64_t seed = 1;
};

/// A benchmark plot: `kind` kLeaves scatters flat elliptic leaves (leaf_segments ×
/// leaf_columns, 2·leaf_columns·(leaf_segments − 1) triangles each) uniformly over the
/// plot, each wholly between canopy_bottom and canopy_top, with a random azimuth and a
/// normal whose cosine from the zenith is uniform in [cos max_inclination_deg, 1]
/// (spherical leaf angles for 90°) facing up. The other kinds lay copies of one plant
/// (built from `rosette`/`maize`/`shrub` with `seed`) on a jittered grid, each turned by
/// a random angle about its own vertical axis. The count of leaves or plants is the one
/// closest to target_triangles; for copies that is within half a plant of the target
/// (within 5 % once the target is ≥ 10 plants). The plot is centred on the origin; copies
/// have their bases in it (their leaves may reach over its edge) and fill the grid row by
/// row from the south-west, so the last row may be partly empty.
struct CanopyParams {
  enum class Kind { kLeaves, kRosette, kMaize, kShrub };
  Kind kind = Kind::kLeaves;
  std::size_t target_triangles = 1000000;  ///< ≥ 1
  double plot_size_x = 10.0;          ///< m, east–west extent, > 0
  double plot_size_y = 10.0;          ///< m, north–south extent, > 0
  // kLeaves:
  double leaf_length = 0.08;          ///< m, > 0
  double leaf_width = 0.04;           ///< m, > 0
  double canopy_bottom = 0.05;        ///< m, lowest leaf point allowed, ≥ 0
  double canopy_top = 1.0;            ///< m, highest leaf point allowed, ≥ canopy_bottom + leaf_length
  double max_inclination_deg = 90.0;  ///< (0, 90]
  int leaf_segments = 6;              ///< 2–100
  int leaf_columns = 2;               ///< 1–100
  // copies:
  double position_jitter = 0.3;       ///< ± uniform offset of each plant, in grid spacings, [0, 0.5]
  RosetteParams rosette;              ///< the plant copied by kRosette (its seed is ignored)
  MaizeParams maize;                  ///< the plant copied by kMaize (its seed is ignored)
  ShrubParams shrub;                  ///< the plant copied by kShrub (its seed is ignored)
  uint64_t seed = 1;
};

Mesh make_rosette(const RosetteParams& params);
Mesh make_maize_like(const MaizeParams& params);
Mesh make_shrub(const ShrubParams& params);
Mesh make_canopy(const CanopyParams& params);

/// Counts and sizes of a mesh, e.g. for a table of test plants.
struct MeshStats {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::size_t leaves = 0;             ///< all organs
  std::size_t receiver_leaves = 0;    ///< organs with receiver = true
  std::size_t receiver_triangles = 0;
  double total_area = 0.0;            ///< m², all triangles, one-sided
  double receiver_area = 0.0;         ///< m², one-sided, triangles of receiver organs
  Bounds bounds;                      ///< of the positions
};
MeshStats mesh_stats(const Mesh& mesh);

}  // namespace skyleaf

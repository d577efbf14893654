#pragma once
/// Plant meshes in and out: OBJ and PLY files to a `Mesh` in ENU metres, with leaves
/// told apart, and scored meshes back out as PLY or OBJ.
///
/// Every face of the file is accounted for: it is scored (split into triangles that keep
/// its 0-based file face index) or it is skipped and counted with its reason in
/// `MeshLoadReport`. Nothing is dropped silently.
#include "skyleaf/mesh/mesh.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace skyleaf {

/// How to read a file's coordinates into the ENU frame (x east, y north, z up), metres.
/// Applied in this order: up axis, unit, north rotation (no translation).
struct MeshLoadOptions {
  /// Up axis of the file. kZ: x east, y north, z up (as ENU). kY: x east, y up, −z north,
  /// so file (x, y, z) becomes ENU (x, −z, y) — a rotation, windings are kept.
  enum class Up { kZ, kY } up = Up::kZ;
  /// Metres per file unit: 1 (m), 0.01 (cm), 0.001 (mm). See parse_unit().
  double unit_to_m = 1.0;
  /// Azimuth, degrees clockwise from true north seen from above, that the file's north
  /// axis (+y for kZ, −z for kY) really points to. The scene is turned clockwise about
  /// the vertical by this angle: with 90, file north becomes east, file east becomes
  /// south, i.e. the file's (0, 1, 0) (Z-up) lands on ENU (1, 0, 0).
  double north_deg = 0.0;
};

/// What load_mesh() found and did. Faces are the file's faces (polygons count once).
/// faces_in_file == faces_scored + skipped_degenerate.
struct MeshLoadReport {
  std::size_t vertices = 0;               ///< vertices in the file (all kept, even unused)
  std::size_t faces_in_file = 0;          ///< every face statement / PLY face element
  std::size_t faces_scored = 0;           ///< faces that gave at least one triangle
  std::size_t triangles = 0;              ///< triangles in the Mesh
  std::size_t polygons_triangulated = 0;  ///< scored faces with more than 3 corners
  /// Skipped faces, all reasons: the sum of the three counts below.
  std::size_t skipped_degenerate = 0;
  std::size_t skipped_zero_area = 0;         ///< all corners collinear or coincident
  std::size_t skipped_repeated_index = 0;    ///< a vertex index used twice in one face
  std::size_t skipped_too_few_corners = 0;   ///< fewer than 3 corners
  /// Zero-area triangles dropped from inside scored polygons (the polygon's other
  /// triangles are kept; not a skipped face).
  std::size_t zero_area_triangles_in_polygons = 0;
  /// Scored faces whose corners carry different vertex-colour labels (colour labels only).
  std::size_t faces_straddling_labels = 0;
  /// "ply face leaf_id", "ply face organ_id", "obj groups", "obj objects",
  /// "ply vertex colour (majority per face)" or "connected components".
  std::string leaf_source;
  /// Groups/objects whose name contains "leaf" or "leave" (any case) and that were split
  /// into their connected components, one leaf each.
  std::vector<std::string> groups_split_into_components;
  std::size_t leaves = 0;           ///< leaves in the Mesh
  /// Leaves that form a closed surface (every edge, after welding equal positions, used
  /// by exactly two of the leaf's triangles): thin shells whose one-sided area is about
  /// half their triangle area.
  std::size_t closed_leaves = 0;
  /// Closed leaves wound inward (negative enclosed volume): their counter-clockwise
  /// front faces point into the leaf.
  std::size_t closed_leaves_inward = 0;
  /// Edges (after welding equal positions) used by more than two triangles of one leaf.
  std::size_t non_manifold_edges = 0;
  std::vector<std::string> warnings;  ///< anything odd that did not stop the load
};

/// "m", "cm" or "mm" → metres per unit (1, 0.01, 0.001). InputError otherwise.
double parse_unit(const std::string& unit);

/// Loads an .obj or .ply file (extension case-insensitive) into ENU metres.
///
/// Leaves, first rule that applies: PLY face property `leaf_id` (else `organ_id`), one
/// leaf per id, named "leaf_<id>" (or by a `comment leaf_name <id> <name>` header line,
/// as write_scored_ply writes); OBJ groups (`g`), else objects (`o`), named by the group —
/// a group whose name contains "leaf"/"leave" is split into connected components named
/// "<group>:<k>" (k from 0; the plain group name when it is one piece) — unless all scored
/// faces share one group; PLY per-vertex colours (each face takes the majority colour of
/// its corners, ties to the earliest corner), named "colour_R_G_B"; otherwise connected
/// components "component_<k>", connected through shared vertex indices and through
/// vertices at exactly equal positions (welded for connectivity only).
/// Leaves are numbered in order of their first scored face.
///
/// Throws InputError (naming the file and the line, or the element index for binary PLY)
/// for a missing file, an unknown extension, syntax errors, non-finite coordinates,
/// indices out of range, truncated files, header counts the file cannot hold, data after
/// the last element a PLY header declares (a count too small), or no
/// scored faces; IoError when an existing file cannot be read. `report` may be null.
Mesh load_mesh(const std::string& path, const MeshLoadOptions& options, MeshLoadReport* report);

/// load_mesh on a file's bytes already in memory (the fuzz harnesses use it): `name`
/// stands for the file in every message and its extension (.obj or .ply, any case)
/// picks the reader. The same results and the same InputErrors as load_mesh.
Mesh load_mesh_from_bytes(const std::string& bytes, const std::string& name, const MeshLoadOptions& options,
                          MeshLoadReport* report);

/// The per-face scalar properties of a PLY file other than `leaf_id`/`organ_id`, in file
/// face order, as doubles — e.g. to read back what write_scored_ply wrote. InputError as
/// for load_mesh.
std::vector<std::pair<std::string, std::vector<double>>> read_ply_face_properties(
    const std::string& path);

/// Writes `mesh` as PLY, atomically: binary little endian by default, ASCII on request.
/// Vertices: x, y, z as double (ENU metres; float would round a plant 10 km out to
/// 1 mm). Faces, one per triangle in mesh order:
/// `vertex_indices` (uchar count, int indices), `leaf_id` (int, the index into
/// mesh.leaves; each leaf's name is in a `comment leaf_name <id> <name>` header line),
/// then each `face_properties` entry as a double property (doubles so that fluxes and
/// their sums round-trip exactly). ASCII writes 17 significant digits, so every value
/// round-trips. Each property needs one value per triangle
/// and a name without whitespace (checked: std::logic_error). IoError on write failure.
void write_scored_ply(const std::string& path, const Mesh& mesh,
                      const std::vector<std::pair<std::string, std::vector<double>>>& face_properties,
                      bool binary = true);

/// Writes `mesh` as OBJ, atomically: all positions (`v`, ENU metres, Z up, %.9g), then
/// for each leaf with triangles a `g <leaf name>` line and its triangles (1-based).
/// IoError on write failure.
void write_obj(const std::string& path, const Mesh& mesh);

}  // namespace skyleaf

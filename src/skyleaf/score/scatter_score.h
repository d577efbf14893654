#pragma once
/// `--optics` in a score run (docs/scattering.md, "From the command line"): the optics
/// resolved on the scored mesh, the scatter rays traced once through the plant's scene,
/// and every band carried through its bounces from its share of the direct light.
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/scatter/optics_file.h"
#include "skyleaf/scatter/optics_resolve.h"
#include "skyleaf/scatter/scatter_transport.h"
#include "skyleaf/scene/scene.h"
#include "skyleaf/sky/sky_source.h"
#include "skyleaf/trace/ground_map.h"
#include "skyleaf/trace/leaf_flux.h"
#include "skyleaf/trace/visibility.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// The scatter setting of ScoreOptions: the parsed optics file and the transport's knobs.
struct ScatterSettings {
  OpticsFile optics;
  int rays_per_face = 64;     ///< --scatter-rays K
  int max_bounces = 100;      ///< --bounces N
  double tolerance = 1e-3;    ///< --scatter-tol X
};

struct ScatterScore {
  OpticsFile optics;               ///< as read (for the summary)
  ResolvedOptics resolved;
  std::vector<BandTransport> bands;  ///< one per optics band, in the file's order
  std::vector<double> shares;        ///< each band's share of the direct light
  bool ground_grid = false;          ///< the --ground-plane grid took part in the transport
  uint64_t rays = 0;
  double trace_seconds = 0.0;
};

/// Throws InputError for knobs out of range (K < 1, N < 0, tolerance not in (0, 1)).
void check_scatter_knobs(const ScatterSettings& settings);

/// Throws InputError for knobs out of range (K < 1, N < 0, tolerance not in (0, 1)) and
/// for what the transport cannot do yet with this run: --refine (it refines the
/// receivers only), a relative sky (no watts to count) and --ground-plane with --ground RULE
/// (the sky-light mode) (the ground would be counted twice).
void check_scatter_settings(const ScatterSettings& settings, bool refine, const SkySource& sky,
                            bool ground_sky_light_mode);

/// Runs the transport. `flux` must cover every triangle (the direct pass with every
/// triangle receiving: non-receivers still reflect). `ground` (--ground-plane, its
/// Lambertian mode, the direct pass without any ground light) takes part as the
/// transport's ground grid with its direct light from the map; null: rays going down
/// that meet nothing are absorbed by a black ground. Throws InputError as
/// resolve_optics and the transport do.
ScatterScore score_scatter(const Mesh& mesh, const SceneLayout* layout, const EmbreeScene& scene,
                           const FluxResult& flux, const GroundMap* ground, const ScatterSettings& settings);

}  // namespace skyleaf

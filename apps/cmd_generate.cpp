// `skyleaf generate`: the procedural plants that data/plants/ bundles, and canopies of
// any size for benchmarks.
#include "commands.h"

#include <skyleaf/core/error.h>
#include <skyleaf/mesh/mesh_io.h>
#include <skyleaf/mesh/plant_generator.h>

#include <memory>

namespace skyleaf::cli {
namespace {

struct GenerateArgs {
  std::string kind;
  std::string output;
  uint64_t seed = 1;
  std::size_t triangles = 1000000;
  std::string canopy_of = "leaves";
  bool quiet = false;
};

void run_generate(const GenerateArgs& a, std::ostream& out) {
  Mesh mesh;
  if (a.kind == "rosette") {
    RosetteParams p;
    p.seed = a.seed;
    mesh = make_rosette(p);
  } else if (a.kind == "maize") {
    MaizeParams p;
    p.seed = a.seed;
    mesh = make_maize_like(p);
  } else if (a.kind == "shrub") {
    ShrubParams p;
    p.seed = a.seed;
    mesh = make_shrub(p);
  } else if (a.kind == "canopy") {
    CanopyParams p;
    p.seed = a.seed;
    p.target_triangles = a.triangles;
    if (a.canopy_of == "leaves") p.kind = CanopyParams::Kind::kLeaves;
    else if (a.canopy_of == "rosette") p.kind = CanopyParams::Kind::kRosette;
    else if (a.canopy_of == "maize") p.kind = CanopyParams::Kind::kMaize;
    else if (a.canopy_of == "shrub") p.kind = CanopyParams::Kind::kShrub;
    else throw InputError("--of '" + a.canopy_of + "' must be leaves, rosette, maize or shrub");
    mesh = make_canopy(p);
  } else {
    throw InputError("unknown plant '" + a.kind + "' (expected rosette, maize, shrub or canopy)");
  }
  const std::string ext = a.output.size() > 4 ? a.output.substr(a.output.size() - 4) : "";
  if (ext == ".ply")
    write_scored_ply(a.output, mesh, {}, true);
  else if (ext == ".obj")
    write_obj(a.output, mesh);
  else
    throw InputError("-o '" + a.output + "' must end in .obj or .ply");
  if (!a.quiet) {
    const MeshStats s = mesh_stats(mesh);
    out << "skyleaf generate: " << a.kind << " with " << s.triangles << " triangles, " << s.leaves << " organs ("
        << s.receiver_leaves << " leaves, " << s.receiver_area << " m2 of leaf) -> " << a.output << "\n";
  }
}

}  // namespace

void add_generate_command(CLI::App& app, Command& command) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* sub = app.add_subcommand("generate", "write a procedural plant (the bundled ones) or a canopy");
  sub->add_option("kind", args->kind, "rosette, maize, shrub or canopy")->required();
  sub->add_option("-o,--output", args->output, "output mesh, .obj (one group per organ) or .ply")->required();
  sub->add_option("--seed", args->seed, "random seed (default 1: the bundled plants)");
  sub->add_option("--triangles", args->triangles, "canopy: target triangle count (default 1000000)");
  sub->add_option("--of", args->canopy_of, "canopy: leaves (default), rosette, maize or shrub copies");
  sub->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  sub->callback([args, &command] { command.action = [args](std::ostream& out, std::ostream&) { run_generate(*args, out); }; });
}

}  // namespace skyleaf::cli

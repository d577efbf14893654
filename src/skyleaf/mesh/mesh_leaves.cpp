// Which leaf each scored triangle belongs to: from the file's labels (PLY face ids, OBJ
// groups, PLY vertex colours) or, failing those, from connectivity. Connectivity treats
// vertices at exactly equal positions as one (files often duplicate vertices along
// seams), without changing the mesh.
#include "skyleaf/mesh/mesh_io_internal.h"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace skyleaf::mesh_io {
namespace {

constexpr uint32_t kNone = 0xffffffffu;

// More distinct colours than this are texture-like colouring, not organ labels.
constexpr std::size_t kMaxColourLabels = 256;

// weld[v]: the lowest-index vertex at exactly the position of v.
std::vector<uint32_t> weld_equal_positions(const std::vector<Vec3>& pos) {
  std::vector<uint32_t> order(pos.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto less = [&](uint32_t a, uint32_t b) {
    return std::tie(pos[a].x, pos[a].y, pos[a].z, a) < std::tie(pos[b].x, pos[b].y, pos[b].z, b);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<uint32_t> weld(pos.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    weld[order[i]] = i > 0 && pos[order[i]] == pos[order[i - 1]] ? weld[order[i - 1]] : order[i];
  return weld;
}

// Connected components of subsets of the triangles, through welded vertices. One
// instance serves many subsets: only the vertices a subset touches are reset.
class Components {
 public:
  explicit Components(std::size_t vertices) : parent_(vertices) { std::iota(parent_.begin(), parent_.end(), 0u); }

  // Component number per triangle of `subset`, numbered by first appearance.
  std::vector<uint32_t> label(const Mesh& mesh, const std::vector<uint32_t>& weld,
                              const std::vector<uint32_t>& subset, uint32_t& count) {
    for (uint32_t t : subset) {
      const auto& c = mesh.triangles[t];
      unite(weld[c[0]], weld[c[1]]);
      unite(weld[c[0]], weld[c[2]]);
    }
    std::unordered_map<uint32_t, uint32_t> number;
    std::vector<uint32_t> out;
    out.reserve(subset.size());
    for (uint32_t t : subset) {
      const uint32_t root = find(weld[mesh.triangles[t][0]]);
      out.push_back(number.emplace(root, static_cast<uint32_t>(number.size())).first->second);
    }
    count = static_cast<uint32_t>(number.size());
    for (uint32_t v : touched_) parent_[v] = v;
    touched_.clear();
    return out;
  }

 private:
  uint32_t find(uint32_t v) {
    while (parent_[v] != v) {
      parent_[v] = parent_[parent_[v]];
      v = parent_[v];
    }
    return v;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a > b) std::swap(a, b);
    parent_[b] = a;
    touched_.push_back(b);
  }

  std::vector<uint32_t> parent_;
  std::vector<uint32_t> touched_;
};

bool leafy_name(std::string name) {
  for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return name.find("leaf") != std::string::npos || name.find("leave") != std::string::npos;
}

std::vector<uint32_t> all_triangles(const Mesh& mesh) {
  std::vector<uint32_t> all(mesh.triangles.size());
  std::iota(all.begin(), all.end(), 0u);
  return all;
}

void by_components(Mesh& mesh, const std::vector<uint32_t>& weld, Components& components) {
  uint32_t count = 0;
  mesh.triangle_leaf = components.label(mesh, weld, all_triangles(mesh), count);
  for (uint32_t k = 0; k < count; ++k) mesh.leaves.push_back(Leaf{"component_" + std::to_string(k), -1, true});
}

void by_face_ids(const RawMesh& raw, Mesh& mesh) {
  std::unordered_map<int64_t, uint32_t> leaf_of;
  for (uint32_t f : mesh.triangle_source_face) {
    const int64_t id = raw.face_id[f];
    const auto [it, inserted] = leaf_of.emplace(id, static_cast<uint32_t>(mesh.leaves.size()));
    if (inserted) {
      const auto name = raw.id_names.find(id);
      mesh.leaves.push_back(Leaf{name != raw.id_names.end() ? name->second : "leaf_" + std::to_string(id), id, true});
    }
    mesh.triangle_leaf.push_back(it->second);
  }
}

// One leaf per group; a leafy group in several pieces gives one leaf per piece.
void by_groups(const RawMesh& raw, Mesh& mesh, const std::vector<uint32_t>& weld, Components& components,
               MeshLoadReport& report) {
  std::vector<std::vector<uint32_t>> members(raw.group_names.size());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) members[raw.face_group[mesh.triangle_source_face[t]]].push_back(t);
  std::vector<uint32_t> piece(mesh.triangles.size(), 0);
  std::vector<uint32_t> pieces(raw.group_names.size(), 1);
  for (std::size_t g = 0; g < members.size(); ++g) {
    if (members[g].empty() || !leafy_name(raw.group_names[g])) continue;
    const std::vector<uint32_t> label = components.label(mesh, weld, members[g], pieces[g]);
    for (std::size_t i = 0; i < label.size(); ++i) piece[members[g][i]] = label[i];
    if (pieces[g] > 1) report.groups_split_into_components.push_back(raw.group_names[g]);
  }
  std::vector<std::vector<uint32_t>> leaf_of(raw.group_names.size());
  mesh.triangle_leaf.resize(mesh.triangles.size());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const uint32_t g = raw.face_group[mesh.triangle_source_face[t]];
    if (leaf_of[g].empty()) leaf_of[g].assign(pieces[g], kNone);
    uint32_t& leaf = leaf_of[g][piece[t]];
    if (leaf == kNone) {
      leaf = static_cast<uint32_t>(mesh.leaves.size());
      const std::string& name = raw.group_names[g];
      mesh.leaves.push_back(Leaf{pieces[g] > 1 ? name + ":" + std::to_string(piece[t]) : name, -1, true});
    }
    mesh.triangle_leaf[t] = leaf;
  }
}

// Each face takes the colour most of its corners have (ties: the earliest corner's).
// False when the colours are not labels (one colour, or too many).
bool by_colours(const RawMesh& raw, Mesh& mesh, MeshLoadReport& report) {
  const auto pack = [](const std::array<uint8_t, 3>& c) { return (uint32_t{c[0]} << 16) | (uint32_t{c[1]} << 8) | c[2]; };
  std::unordered_map<uint32_t, uint32_t> leaf_of;
  std::vector<uint32_t> face_colour;
  std::vector<std::array<uint8_t, 3>> colour_of_leaf;
  std::size_t straddling = 0;
  uint32_t last_face = kNone, label = 0;
  mesh.triangle_leaf.resize(mesh.triangles.size());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const uint32_t f = mesh.triangle_source_face[t];
    if (f != last_face) {  // a face's triangles are consecutive
      last_face = f;
      face_colour.clear();
      for (uint32_t c = raw.face_start[f]; c < raw.face_start[f + 1]; ++c)
        face_colour.push_back(pack(raw.vertex_colour[raw.corners[c]]));
      std::size_t best = 0, best_count = 0;
      for (std::size_t i = 0; i < face_colour.size(); ++i) {
        const auto n = static_cast<std::size_t>(std::count(face_colour.begin(), face_colour.end(), face_colour[i]));
        if (n > best_count) best = i, best_count = n;
      }
      if (best_count < face_colour.size()) ++straddling;
      const uint32_t corner = raw.corners[raw.face_start[f] + best];
      const auto [it, inserted] = leaf_of.emplace(face_colour[best], static_cast<uint32_t>(colour_of_leaf.size()));
      if (inserted) colour_of_leaf.push_back(raw.vertex_colour[corner]);
      label = it->second;
      if (colour_of_leaf.size() > kMaxColourLabels) break;
    }
    mesh.triangle_leaf[t] = label;
  }
  if (colour_of_leaf.size() < 2 || colour_of_leaf.size() > kMaxColourLabels) {
    mesh.triangle_leaf.clear();
    report.warnings.push_back(colour_of_leaf.size() < 2
                                  ? "vertex colours are all one colour; leaves are connected components"
                                  : "more than " + std::to_string(kMaxColourLabels) +
                                        " vertex colours: taken as appearance, not labels; leaves are connected components");
    return false;
  }
  for (const auto& c : colour_of_leaf)
    mesh.leaves.push_back(Leaf{"colour_" + std::to_string(c[0]) + "_" + std::to_string(c[1]) + "_" + std::to_string(c[2]), -1, true});
  report.faces_straddling_labels = straddling;
  if (straddling > 0)
    report.warnings.push_back(std::to_string(straddling) +
                              " faces have corners of different colours; each took its majority colour");
  return true;
}

// Closed leaves (and how they are wound) and non-manifold edges, over welded edges
// within each leaf.
void edge_statistics(const Mesh& mesh, const std::vector<Vec3>& pos, const std::vector<uint32_t>& weld,
                     MeshLoadReport& report) {
  std::vector<std::array<uint32_t, 3>> edges;  // leaf, low vertex, high vertex
  edges.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = weld[mesh.triangles[t][static_cast<std::size_t>(k)]];
      const uint32_t b = weld[mesh.triangles[t][static_cast<std::size_t>((k + 1) % 3)]];
      edges.push_back({mesh.triangle_leaf[t], std::min(a, b), std::max(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<char> open(mesh.leaves.size(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) open[edges[i][0]] = 1;
    if (j - i > 2) ++report.non_manifold_edges;
    i = j;
  }
  report.closed_leaves = static_cast<std::size_t>(std::count(open.begin(), open.end(), 0));

  // Six times the enclosed volume, by the divergence theorem: negative when the
  // counter-clockwise front faces point into the leaf.
  std::vector<double> volume(mesh.leaves.size(), 0.0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& c = mesh.triangles[t];
    volume[mesh.triangle_leaf[t]] += glm::dot(pos[c[0]], glm::cross(pos[c[1]], pos[c[2]]));
  }
  for (std::size_t leaf = 0; leaf < volume.size(); ++leaf)
    if (!open[leaf] && volume[leaf] < 0.0) ++report.closed_leaves_inward;
  if (report.closed_leaves > 0)
    report.warnings.push_back(std::to_string(report.closed_leaves) + " leaves are closed shells (one-sided area is about half their triangle area); " +
                              std::to_string(report.closed_leaves_inward) + " of them are wound inward");
}

}  // namespace

void assign_leaves(const RawMesh& raw, Mesh& mesh, MeshLoadReport& report) {
  const std::vector<uint32_t> weld = weld_equal_positions(raw.positions);
  Components components(raw.positions.size());
  mesh.leaves.clear();
  mesh.triangle_leaf.clear();

  bool several_groups = false;
  if (!raw.face_group.empty()) {
    const uint32_t first = raw.face_group[mesh.triangle_source_face.front()];
    for (uint32_t f : mesh.triangle_source_face) several_groups = several_groups || raw.face_group[f] != first;
    if (!several_groups)
      report.warnings.push_back(std::string("every scored face is in the one ") +
                                (raw.group_source == "obj groups" ? "group" : "object") + " '" +
                                raw.group_names[first] + "'; leaves are connected components");
  }

  if (!raw.face_id.empty()) {
    report.leaf_source = raw.face_id_source;
    by_face_ids(raw, mesh);
  } else if (several_groups) {
    report.leaf_source = raw.group_source;
    by_groups(raw, mesh, weld, components, report);
  } else if (!raw.vertex_colour.empty() && by_colours(raw, mesh, report)) {
    report.leaf_source = "ply vertex colour (majority per face)";
  } else {
    report.leaf_source = "connected components";
    by_components(mesh, weld, components);
  }
  report.leaves = mesh.leaves.size();
  edge_statistics(mesh, raw.positions, weld, report);
}

}  // namespace skyleaf::mesh_io

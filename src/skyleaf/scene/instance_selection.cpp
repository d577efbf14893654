#include "skyleaf/scene/instance_selection.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/number_text.h"

#include <algorithm>
#include <sstream>

namespace skyleaf {

std::vector<uint8_t> parse_instance_list(const std::string& list, std::size_t count) {
  const std::string what = "--instances '" + list + "'";
  std::vector<uint8_t> selected(count, 0);
  std::stringstream tokens(list);
  std::string token;
  bool any = false;
  while (std::getline(tokens, token, ',')) {
    const std::size_t dash = token.find('-', 1);
    int64_t lo = 0, hi = 0;
    const bool ok = dash == std::string::npos
                        ? parse_int(token, lo) && ((hi = lo), true)
                        : parse_int(token.substr(0, dash), lo) && parse_int(token.substr(dash + 1), hi);
    if (!ok || lo < 0 || hi < lo)
      throw InputError(what + ": '" + token + "' is not an index or a range A-B of 0-based instance indices");
    if (static_cast<uint64_t>(hi) >= count)
      throw InputError(what + ": instance " + std::to_string(hi) + " does not exist (the scene has " +
                       std::to_string(count) + ", numbered from 0)");
    for (int64_t i = lo; i <= hi; ++i) selected[static_cast<std::size_t>(i)] = 1;
    any = true;
  }
  if (!any) throw InputError(what + ": lists no instance");
  return selected;
}

void select_instances(const SceneLayout& layout, const std::string& list, std::vector<uint8_t>& receiver) {
  if (list.empty()) return;
  std::size_t count = 0;
  for (const SceneMeshInfo& m : layout.meshes) count = std::max(count, m.instances);
  const std::vector<uint8_t> selected = parse_instance_list(list, count);
  bool any = false;
  for (std::size_t t = 0; t < receiver.size(); ++t) {
    receiver[t] = receiver[t] && selected[layout.parts[layout.triangle_part[t]].instance];
    any |= receiver[t] != 0;
  }
  if (!any) throw InputError("--instances '" + list + "': no receiving leaf of the selected instances (and --receivers)");
}

}  // namespace skyleaf

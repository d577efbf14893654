#include "skyleaf/sky/light.h"

#include "skyleaf/core/error.h"

namespace skyleaf {

const char* light_kind_name(LightKind kind) {
  switch (kind) {
    case LightKind::kSky: return "sky";
    case LightKind::kSun: return "sun";
    case LightKind::kGround: return "ground";
  }
  return "?";
}

LightKind parse_light_kind(const std::string& name) {
  if (name == "sky") return LightKind::kSky;
  if (name == "sun") return LightKind::kSun;
  if (name == "ground") return LightKind::kGround;
  throw InputError("unknown light kind '" + name + "' (expected sky, sun or ground)");
}

}  // namespace skyleaf

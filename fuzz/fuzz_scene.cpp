// libFuzzer target: the scene description, the same bytes as JSON and as CSV. Only the
// text is parsed (no mesh is opened), so each input takes microseconds.
#include "fuzz_check.h"
#include "scene_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace skyleaf;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const std::string name : {"fuzz_scene.json", "fuzz_scene.csv"}) {
    fuzz::expect_clean(name, [&] {
      const SceneDescription s = name == "fuzz_scene.json" ? parse_scene_json(text, name, "base")
                                                           : parse_scene_csv(text, name, "base");
      const std::string broken = fuzz::scene_inconsistency(s);
      if (!broken.empty()) fuzz::violated("scene", broken);
    });
  }
  return 0;
}

// libFuzzer target: the instance table (x,y[,z,rot_deg]) of a scene mesh.
#include "fuzz_check.h"
#include "scene_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace skyleaf;
  const std::string name = "fuzz_instances.csv";
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_clean(name, [&] {
    const std::string broken = fuzz::instances_inconsistency(parse_instance_table(text, name));
    if (!broken.empty()) fuzz::violated("instances", broken);
  });
  return 0;
}

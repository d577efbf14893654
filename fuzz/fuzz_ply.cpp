// libFuzzer target: the PLY reader, ASCII and binary (the header picks the format; the
// corpus and dictionary hold both), through load_mesh, and the face-property reader
// that reads back scored meshes.
#include "fuzz_check.h"
#include "skyleaf/mesh/mesh_io_internal.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace skyleaf;
  const std::string name = "fuzz.ply";
  fuzz::fuzz_mesh(data, size, name);
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expect_clean(name, [&] {
    const mesh_io::RawMesh raw = mesh_io::read_ply(name, bytes, true);
    for (const auto& [property, values] : raw.extra_face_properties)
      if (values.size() != raw.face_count()) fuzz::violated("ply", "not one value of " + property + " per face");
  });
  return 0;
}

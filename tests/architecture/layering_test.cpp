// The tree is the architecture (docs/architecture.md): every include inside src/skyleaf
// points to the file's own layer or to a layer its CMake target links, and each
// third-party library is reached from one file only. Both rules are read from the
// source tree itself, so moving a file or adding a layer needs no edit here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = fs::path(SKYLEAF_SOURCE_DIR) / "src" / "skyleaf";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// python/ holds the bindings of the Python package: no layer, but on top of every
// layer like apps/ (Architecture.PythonBindingsSitOnTop).
const char* const kBindings = "python";

std::vector<fs::path> layer_folders() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kSource))
    if (e.is_directory() && e.path().filename() != kBindings) out.push_back(e.path());
  return out;
}

// Direct layer dependencies, from the skyleaf_layer(NAME PUBLIC skyleaf_X …) call.
std::map<std::string, std::set<std::string>> direct_dependencies() {
  std::map<std::string, std::set<std::string>> deps;
  const std::regex call(R"(skyleaf_layer\(\s*(\w+)([^)]*)\))");
  const std::regex dep(R"(skyleaf_(\w+))");
  for (const fs::path& folder : layer_folders()) {
    const std::string text = read_text(folder / "CMakeLists.txt");
    std::smatch m;
    EXPECT_TRUE(std::regex_search(text, m, call)) << folder << "/CMakeLists.txt has no skyleaf_layer() call";
    if (m.empty()) continue;
    EXPECT_EQ(m[1].str(), folder.filename().string()) << "layer target named apart from its folder";
    std::set<std::string>& d = deps[m[1].str()];
    const std::string rest = m[2].str();
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), dep); it != std::sregex_iterator(); ++it)
      d.insert((*it)[1].str());
  }
  return deps;
}

std::set<std::string> reachable(const std::map<std::string, std::set<std::string>>& deps, const std::string& layer) {
  std::set<std::string> seen;
  std::vector<std::string> todo{layer};
  while (!todo.empty()) {
    const std::string l = todo.back();
    todo.pop_back();
    if (!seen.insert(l).second) continue;
    auto it = deps.find(l);
    if (it != deps.end()) todo.insert(todo.end(), it->second.begin(), it->second.end());
  }
  return seen;
}

std::vector<fs::path> sources_of(const fs::path& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".h" || ext == ".cpp" || ext == ".in") out.push_back(e.path());
  }
  return out;
}

}  // namespace

TEST(Architecture, EveryLayerHasAReadmeAndATarget) {
  const auto folders = layer_folders();
  ASSERT_GE(folders.size(), 10u);
  for (const fs::path& folder : folders) {
    EXPECT_TRUE(fs::exists(folder / "README.md")) << folder << " has no README.md";
    EXPECT_TRUE(fs::exists(folder / "CMakeLists.txt")) << folder << " has no CMakeLists.txt";
  }
  EXPECT_TRUE(std::regex_search(read_text(kSource.parent_path().parent_path() / "docs" / "architecture.md"),
                                std::regex("core")));
}

TEST(Architecture, LayerDependenciesHaveNoCycle) {
  const auto deps = direct_dependencies();
  for (const auto& [layer, direct] : deps)
    for (const std::string& d : direct) {
      ASSERT_TRUE(deps.count(d)) << layer << " links skyleaf_" << d << ", which is no layer";
      EXPECT_FALSE(reachable(deps, d).count(layer)) << layer << " and " << d << " depend on each other";
    }
}

TEST(Architecture, IncludesPointDownTheLayers) {
  const auto deps = direct_dependencies();
  const std::regex include(R"(#include\s*["<]skyleaf/(\w+)/[\w.]+[">])");
  int includes = 0;
  for (const fs::path& folder : layer_folders()) {
    const std::string layer = folder.filename().string();
    const std::set<std::string> allowed = reachable(deps, layer);
    for (const fs::path& file : sources_of(folder)) {
      const std::string text = read_text(file);
      for (auto it = std::sregex_iterator(text.begin(), text.end(), include); it != std::sregex_iterator(); ++it) {
        ++includes;
        EXPECT_TRUE(allowed.count((*it)[1].str()))
            << file.lexically_relative(kSource) << " includes " << (*it)[0].str() << ": layer " << layer
            << " does not link skyleaf_" << (*it)[1].str();
      }
    }
  }
  EXPECT_GT(includes, 100);
}

// Each third-party library behind one file: the pattern of its headers and the only
// files (relative to src/skyleaf) that may include them.
TEST(Architecture, EachThirdPartyLibraryBehindOneFile) {
  const std::vector<std::pair<std::string, std::set<std::string>>> rules = {
      {R"(#include\s*<embree\d/)", {"trace/visibility.cpp"}},
      {R"(#include\s*<(Imf|Imath|OpenEXR/))", {"report/exr.cpp"}},
      {R"(#include\s*<OpenMesh/)", {"mesh/mesh_io_openmesh.cpp"}},
      {R"(#include\s*<(cairo|cairo-\w+)\.h>)", {"report/canvas.cpp"}},
      // libpng is gone: Cairo reads and writes PNG.
      {R"(#include\s*<png\.h>)", {}},
      {R"(#include\s*<openssl/)", {"core/file_digest.cpp"}},
      // date's two parts: the header-only calendar and the compiled tz database reader.
      {R"(#include\s*<date/date\.h>)", {"core/utc_time.cpp"}},
      {R"(#include\s*<date/tz\.h>)", {"core/time_zone.cpp"}},
      {R"(#include\s*<netcdf\.h>)", {"core/netcdf_file.cpp"}},
      {R"(#include\s*<utf8(\.h|/))", {"core/utf8_text.cpp"}},
  };
  for (const auto& [pattern, owners] : rules) {
    const std::regex re(pattern);
    std::set<std::string> found;
    for (const fs::path& folder : layer_folders())
      for (const fs::path& file : sources_of(folder))
        if (std::regex_search(read_text(file), re)) found.insert(file.lexically_relative(kSource).generic_string());
    EXPECT_EQ(found, owners) << "files including " << pattern;
  }
}

namespace {
// The order of the layers in src/CMakeLists.txt's foreach, the order of docs/architecture.md.
std::vector<std::string> layer_order() {
  const std::string text = read_text(kSource.parent_path() / "CMakeLists.txt");
  std::smatch m;
  std::regex_search(text, m, std::regex(R"(foreach\(layer ([\w ]+)\))"));
  std::vector<std::string> out;
  std::istringstream words(m[1].str());
  for (std::string w; words >> w;) out.push_back(w);
  return out;
}
}  // namespace

// The scene layer sits between mesh and trace: it needs meshes only, and score (not
// trace) links it today.
TEST(Architecture, SceneSitsBetweenMeshAndTrace) {
  const std::vector<std::string> order = layer_order();
  const auto at = [&](const std::string& l) { return std::find(order.begin(), order.end(), l) - order.begin(); };
  ASSERT_LT(at("scene"), static_cast<long>(order.size()));
  EXPECT_LT(at("mesh"), at("scene"));
  EXPECT_LT(at("scene"), at("trace"));
  const auto deps = direct_dependencies();
  EXPECT_EQ(deps.at("scene"), (std::set<std::string>{"mesh"}));
  EXPECT_TRUE(reachable(deps, "score").count("scene"));
  EXPECT_FALSE(reachable(deps, "scene").count("sky"));
}

// The Python bindings may include any layer; no layer includes them, and nanobind is
// reached from them alone.
TEST(Architecture, PythonBindingsSitOnTop) {
  const fs::path bindings = kSource / kBindings;
  ASSERT_TRUE(fs::exists(bindings / "README.md"));
  ASSERT_TRUE(fs::exists(bindings / "CMakeLists.txt"));
  const std::regex nanobind(R"(#include\s*<nanobind/)");
  const std::regex up(R"(#include\s*["<]skyleaf/python/)");
  for (const fs::path& folder : layer_folders())
    for (const fs::path& file : sources_of(folder)) {
      const std::string text = read_text(file);
      EXPECT_FALSE(std::regex_search(text, nanobind)) << file.lexically_relative(kSource) << " includes nanobind";
      EXPECT_FALSE(std::regex_search(text, up)) << file.lexically_relative(kSource) << " includes the bindings";
    }
  int binding_files = 0;
  for (const fs::path& file : sources_of(bindings)) binding_files += std::regex_search(read_text(file), nanobind);
  EXPECT_GE(binding_files, 3);
}

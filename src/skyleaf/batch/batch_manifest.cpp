#include "skyleaf/batch/batch_manifest.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"
#include "skyleaf/sky/sky_summary.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace skyleaf {

using json = nlohmann::ordered_json;

std::string made_from_json(const RowSources& s) {
  json j;
  j["skyleaf_version"] = skyleaf_version();
  json inputs = json::array();
  for (const InputFile& f : s.inputs)
    inputs.push_back({{"role", f.role}, {"path", f.path}, {"bytes", f.digest.bytes}, {"sha256", f.digest.sha256}});
  j["inputs"] = inputs;
  j["parameters"] = json::parse(s.parameters_json);
  return j.dump();
}

std::string manifest_entry_path(const std::string& out_dir, const std::string& id) {
  return (std::filesystem::path(out_dir) / "manifest" / (id + ".json")).string();
}

std::string row_directory(const std::string& out_dir, const std::string& id) {
  return (std::filesystem::path(out_dir) / "rows" / id).string();
}

void write_manifest_entry(const std::string& out_dir, const ManifestEntry& e) {
  json j;
  j["row"] = e.row;
  j["id"] = e.id;
  j["made_from"] = json::parse(e.made_from);
  json outputs = json::array();
  for (const OutputFile& o : e.outputs)
    outputs.push_back({{"name", o.name}, {"bytes", o.digest.bytes}, {"sha256", o.digest.sha256}});
  j["outputs"] = outputs;
  make_directories((std::filesystem::path(out_dir) / "manifest").string());
  write_text_atomically(manifest_entry_path(out_dir, e.id), j.dump(2) + "\n");
}

void remove_manifest_entry(const std::string& out_dir, const std::string& id) {
  std::error_code ec;
  std::filesystem::remove(manifest_entry_path(out_dir, id), ec);
  if (ec) throw IoError("cannot remove '" + manifest_entry_path(out_dir, id) + "': " + ec.message());
}

std::optional<ManifestEntry> read_manifest_entry(const std::string& out_dir, const std::string& id) {
  std::ifstream in(manifest_entry_path(out_dir, id), std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  try {
    const json j = json::parse(text.str());
    ManifestEntry e;
    e.row = j.at("row").get<std::size_t>();
    e.id = j.at("id").get<std::string>();
    e.made_from = j.at("made_from").dump();
    for (const json& o : j.at("outputs"))
      e.outputs.push_back({o.at("name").get<std::string>(),
                           {o.at("bytes").get<uint64_t>(), o.at("sha256").get<std::string>()}});
    if (e.id != id) return std::nullopt;
    return e;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

bool row_is_complete(const std::string& out_dir, const std::string& id, const std::string& made_from) {
  const std::optional<ManifestEntry> e = read_manifest_entry(out_dir, id);
  if (!e || e->made_from != made_from || e->outputs.empty()) return false;
  const std::filesystem::path dir(row_directory(out_dir, id));
  for (const OutputFile& o : e->outputs) {
    const std::filesystem::path p = dir / o.name;
    std::error_code ec;
    // The size is checked first: a truncated file is found without reading it.
    if (!std::filesystem::is_regular_file(p, ec) || std::filesystem::file_size(p, ec) != o.digest.bytes || ec)
      return false;
    try {
      if (digest_file(p.string()).sha256 != o.digest.sha256) return false;
    } catch (const IoError&) {
      return false;
    }
  }
  return true;
}

}  // namespace skyleaf

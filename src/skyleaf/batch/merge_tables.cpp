#include "skyleaf/batch/merge_tables.h"

#include "skyleaf/batch/batch_manifest.h"
#include "skyleaf/batch/merge_weather.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/csv_format.h"
#include "skyleaf/core/error.h"
#include "skyleaf/sky/sky_summary.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace skyleaf {
namespace {

using json = nlohmann::ordered_json;

// The per-row leaves table's columns (score_output.h, leaves_csv) without energy_j.
const char* const kLeafColumns =
    "leaf_id,name,triangles,area_m2,flux_w,irradiance_w_m2,flux_sun_w,flux_sky_w,flux_ground_w,flux_front_w,"
    "flux_back_w,sunlit_fraction,closed_shell";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The non-empty lines of `text`, without their LF or CRLF.
std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

json row_json(const RowOutcome& r) {
  json j = {{"row", r.row}, {"id", r.id}, {"plant", r.plant}, {"status", row_status_name(r.status)}};
  if (r.status == RowStatus::kFailed) j["reason"] = r.reason;
  if (!r.part_of.empty()) {
    j["part_of"] = r.part_of;
    j["parts"] = r.parts;
  }
  return j;
}

RowStatus parse_status(const std::string& s, const std::string& file) {
  for (RowStatus st : {RowStatus::kSkipped, RowStatus::kDone, RowStatus::kFailed})
    if (s == row_status_name(st)) return st;
  throw InputError(file + ": unknown row status '" + s + "'");
}

// One row of a batch output: its outcome and its leaves lines.
struct OutputRow {
  RowOutcome outcome;
  std::string leaves;
  std::string source;  ///< the folder it came from
};

std::vector<OutputRow> read_batch_output(const std::string& dir) {
  const std::string json_path = (std::filesystem::path(dir) / "batch.json").string();
  if (!std::filesystem::is_regular_file(json_path))
    throw InputError("'" + dir + "' holds no batch.json: not the output of a finished 'skyleaf batch'");
  std::vector<OutputRow> rows;
  std::map<std::size_t, std::size_t> index;  // row → position in rows
  try {
    const json j = json::parse(read_text(json_path));
    for (const json& r : j.at("rows")) {
      OutputRow o;
      o.source = dir;
      o.outcome.row = r.at("row").get<std::size_t>();
      o.outcome.id = r.at("id").get<std::string>();
      o.outcome.plant = r.at("plant").get<std::string>();
      o.outcome.status = parse_status(r.at("status").get<std::string>(), json_path);
      if (o.outcome.status == RowStatus::kFailed) o.outcome.reason = r.at("reason").get<std::string>();
      if (r.contains("part_of")) {
        o.outcome.part_of = r.at("part_of").get<std::string>();
        o.outcome.parts = r.at("parts").get<std::size_t>();
      }
      index[o.outcome.row] = rows.size();
      rows.push_back(std::move(o));
    }
  } catch (const json::exception& e) {
    throw InputError(json_path + ": not a batch summary: " + e.what());
  }
  const std::string leaves_path = (std::filesystem::path(dir) / "leaves.csv").string();
  const std::vector<std::string> lines = text_lines(read_text(leaves_path));
  const std::string header = batch_leaves_header();
  if (lines.empty() || lines[0] + "\n" != header)
    throw InputError(leaves_path + ":1: the header is not that of a batch leaves table (" +
                     header.substr(0, header.size() - 1) + ")");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string where = leaves_path + ":" + std::to_string(i + 1);
    std::size_t row = 0;
    try {
      row = std::stoul(lines[i].substr(0, lines[i].find(',')));
    } catch (const std::exception&) {
      throw InputError(where + ": the row column is not a number");
    }
    const auto it = index.find(row);
    if (it == index.end() || rows[it->second].outcome.status == RowStatus::kFailed)
      throw InputError(where + ": row " + std::to_string(row) + " is not a complete row of " + json_path);
    rows[it->second].leaves += lines[i] + "\n";
  }
  return rows;
}

bool same_row(const OutputRow& a, const OutputRow& b) {
  return a.outcome.id == b.outcome.id && a.outcome.plant == b.outcome.plant &&
         (a.outcome.status == RowStatus::kFailed) == (b.outcome.status == RowStatus::kFailed) &&
         a.outcome.reason == b.outcome.reason && a.outcome.part_of == b.outcome.part_of && a.leaves == b.leaves;
}

// The weather runs whose parts are among `rows`: each joined into OUT/rows/<run>/ when
// every part is complete, else reported. Parts are joined in row order (the jobs file's).
json merge_weather_runs(const std::map<std::size_t, OutputRow>& rows, const std::string& out_dir, MergeReport& report) {
  std::map<std::string, std::vector<const OutputRow*>> runs;
  for (const auto& [row, o] : rows)
    if (!o.outcome.part_of.empty()) runs[o.outcome.part_of].push_back(&o);
  json out = json::array();
  for (const auto& [run, parts] : runs) {
    std::vector<WeatherPart> complete;
    for (const OutputRow* o : parts) {
      if (o->outcome.status == RowStatus::kFailed) continue;
      const std::string stem = std::filesystem::path(o->outcome.plant).stem().string();
      complete.push_back({o->outcome.id, (std::filesystem::path(row_directory(o->source, o->outcome.id)) / stem).string()});
    }
    const std::size_t expected = parts.front()->outcome.parts;
    const bool whole = complete.size() == expected;
    if (whole) {
      const std::string stem = std::filesystem::path(parts.front()->outcome.plant).stem().string();
      merge_weather_parts(complete, (std::filesystem::path(row_directory(out_dir, run)) / stem).string());
      report.runs_merged.push_back(run);
    } else {
      report.runs_incomplete.push_back(run + ": " + std::to_string(complete.size()) + " of " + std::to_string(expected) +
                                       " parts complete");
    }
    out.push_back({{"id", run}, {"parts", expected}, {"complete", complete.size()},
                   {"status", whole ? "merged" : "incomplete"}});
  }
  return out;
}

}  // namespace

std::string batch_leaves_header() { return std::string("row,row_id,") + kLeafColumns + ",energy_j\n"; }

namespace {

/// The first `cells` cells of a CSV line (a quoted cell may hold commas).
std::string first_cells(const std::string& line, std::size_t cells) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (line[i] == ',' && !quoted && --cells == 0) return line.substr(0, i);
  }
  return line;
}

}  // namespace

std::string batch_leaves_lines(std::size_t row, const std::string& id, const std::string& path) {
  // Lines, not CSV records: skyleaf writes leaf names on one line (score_output.h), and
  // copying the bytes keeps every cell exactly as the row's own table has it.
  std::vector<std::string> lines;
  for (std::string& l : text_lines(read_text(path)))
    if (l[0] != '#') lines.push_back(std::move(l));
  const std::string base = kLeafColumns;
  if (lines.empty()) throw InputError(path + ": no leaves table header");
  // A row with --optics adds its bands' columns after these (scatter_output.h): the
  // batch table keeps the columns every row has, the row's own table the rest.
  const std::string header = lines[0];
  const auto starts = [&](const std::string& p) { return header.compare(0, p.size(), p) == 0; };
  const bool energy = header == base + ",energy_j" || starts(base + ",energy_j,");
  const bool scatter = starts(base + (energy ? ",energy_j," : ",")) && header.find("_direct_sun_w") != std::string::npos;
  if (!energy && header != base && !scatter) throw InputError(path + ": not a leaves table header: " + lines[0]);
  const std::size_t cells = static_cast<std::size_t>(std::count(base.begin(), base.end(), ',')) + 1 + (energy ? 1 : 0);
  const std::string prefix = std::to_string(row) + "," + csv_text(id) + ",";
  std::string out;
  for (std::size_t i = 1; i < lines.size(); ++i)
    out += prefix + (scatter ? first_cells(lines[i], cells) : lines[i]) + (energy ? "\n" : ",\n");
  return out;
}

std::string failures_csv(const std::vector<RowOutcome>& rows) {
  std::string text = "row_id,plant,reason\n";
  for (const RowOutcome& r : rows)
    if (r.status == RowStatus::kFailed) {
      std::string reason = r.reason;  // one line per failure
      for (char& c : reason)
        if (c == '\n' || c == '\r') c = ' ';
      text += csv_text(r.id) + "," + csv_text(r.plant) + "," + csv_text(reason) + "\n";
    }
  return text;
}

std::string batch_json(const BatchReport& report, const BatchOptions& options) {
  json j;
  j["program"] = "skyleaf batch";
  j["version"] = skyleaf_version();
  j["jobs"] = options.jobs_path;
  j["shard"] = options.shard;
  j["summary"] = {{"rows", report.rows.size()}, {"skipped", report.skipped}, {"done", report.done},
                  {"failed", report.failed},    {"rays", report.rays},       {"seconds", report.seconds},
                  {"skies_loaded", report.skies_loaded}, {"weather_files_read", report.weather_files_read},
                  {"plants_prepared", report.plants_prepared}};
  json rows = json::array();
  for (const RowOutcome& r : report.rows) rows.push_back(row_json(r));
  j["rows"] = rows;
  return j.dump(2) + "\n";
}

MergeReport merge_batch_outputs(const std::vector<std::string>& inputs, const std::string& out_dir) {
  std::map<std::size_t, OutputRow> merged;
  std::map<std::string, std::size_t> id_row;
  for (const std::string& dir : inputs) {
    for (OutputRow& o : read_batch_output(dir)) {
      const auto [id_it, fresh_id] = id_row.emplace(o.outcome.id, o.outcome.row);
      if (!fresh_id && id_it->second != o.outcome.row)
        throw InputError("row id '" + o.outcome.id + "' names row " + std::to_string(id_it->second) + " in one input and row " +
                         std::to_string(o.outcome.row) + " in '" + dir + "': outputs of different jobs files?");
      const auto it = merged.find(o.outcome.row);
      if (it == merged.end()) {
        merged.emplace(o.outcome.row, std::move(o));
      } else if (!same_row(it->second, o)) {
        throw InputError("row " + std::to_string(o.outcome.row) + " ('" + o.outcome.id + "') differs between '" +
                         it->second.source + "' and '" + dir + "'");
      }
    }
  }
  MergeReport report;
  report.inputs = inputs.size();
  std::string leaves = batch_leaves_header();
  std::vector<RowOutcome> outcomes;
  json rows = json::array();
  for (const auto& [row, o] : merged) {
    outcomes.push_back(o.outcome);
    rows.push_back(row_json(o.outcome));
    leaves += o.leaves;
    ++report.rows;
    if (o.outcome.status == RowStatus::kFailed) ++report.failed;
    else ++report.complete;
    for (char c : o.leaves) report.leaves += c == '\n';
  }
  make_directories(out_dir);
  const json runs = merge_weather_runs(merged, out_dir, report);
  const std::filesystem::path out(out_dir);
  write_text_atomically((out / "leaves.csv").string(), leaves);
  write_text_atomically((out / "failures.csv").string(), failures_csv(outcomes));
  json j;
  j["program"] = "skyleaf merge";
  j["version"] = skyleaf_version();
  j["inputs"] = inputs;
  j["summary"] = {{"rows", report.rows}, {"complete", report.complete}, {"failed", report.failed},
                  {"leaves", report.leaves}};
  j["rows"] = rows;
  if (!runs.empty()) j["weather_runs"] = runs;
  write_text_atomically((out / "batch.json").string(), j.dump(2) + "\n");
  return report;
}

}  // namespace skyleaf

#include "skyleaf/batch/batch.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/batch/batch_manifest.h"
#include "skyleaf/core/error.h"
#include "skyleaf/batch/merge_tables.h"
#include "skyleaf/batch/shared_cache.h"
#include "skyleaf/score/score_output.h"
#include "skyleaf/score/weather_job.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <regex>

namespace skyleaf {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// An exclusive lock on OUT/.lock for the run: two runs writing one OUT would delete each
// other's temporary files and interleave rows. flock is released by the kernel when the
// process dies, SIGKILL included, so a killed run never leaves OUT locked.
class OutputLock {
 public:
  explicit OutputLock(const std::string& out_dir) {
    const std::string path = (fs::path(out_dir) / ".lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw IoError("cannot create '" + path + "': " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError("'" + out_dir + "' is in use by another 'skyleaf batch' (" + path +
                       " is locked); give each run (each shard) its own output folder");
    }
  }
  ~OutputLock() { ::close(fd_); }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

// Temporary files of atomic_file.h ("<name>.tmp.<pid>.<n>") that killed runs left: with
// the lock held no other run is writing them.
void remove_stale_temporaries(const std::string& out_dir) {
  static const std::regex temporary(R"(.*\.tmp\.[0-9]+\.[0-9]+)");
  std::error_code ec;
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(out_dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec) && std::regex_match(it->path().filename().string(), temporary))
      stale.push_back(it->path());
  for (const fs::path& p : stale) fs::remove(p, ec);
}

// Every file digest once per run: a plant shared by many rows is hashed once.
class DigestCache {
 public:
  const FileDigest& operator()(const std::string& path) {
    auto it = digests_.find(path);
    if (it == digests_.end()) it = digests_.emplace(path, digest_file(path)).first;
    return it->second;
  }

 private:
  std::map<std::string, FileDigest> digests_;
};

RowSources row_sources(const BatchRow& row, DigestCache& digests) {
  if (!fs::is_regular_file(row.plant)) throw InputError("plant file '" + row.plant + "' does not exist");
  RowSources s;
  s.inputs.push_back({"plant", row.plant, digests(row.plant)});
  if (!row.sky.directory.empty()) {
    for (const char* name : {"lights.csv", "sky.json"}) {
      const std::string p = (fs::path(row.sky.directory) / name).string();
      if (fs::is_regular_file(p)) s.inputs.push_back({std::string("sky ") + name, p, digests(p)});
    }
  }
  if (row.weather) {
    const std::string& w = row.weather->file.path;
    if (!fs::is_regular_file(w)) throw InputError("weather file '" + w + "' does not exist");
    s.inputs.push_back({"weather", w, digests(w)});
  }
  if (row.options.scatter) s.inputs.push_back({"optics", row.options.scatter->optics.path, digests(row.options.scatter->optics.path)});
  s.parameters_json = row_parameters_json(row);
  return s;
}

// What a row's tile is: "" for a plant alone, the plot asked for otherwise ("bounds":
// the mesh's x/y bounds).
nlohmann::json periodic_json(const std::optional<PeriodicOptions>& periodic) {
  if (!periodic) return "";
  if (!periodic->plot) return {{"plot", "bounds"}};
  return {{"plot", {periodic->plot->x_m, periodic->plot->y_m}}};
}

// Rows sharing one plant file read with the same frame options, alone or as the same
// tile, share its scene.
std::string plant_key(const BatchRow& row) {
  const MeshLoadOptions& o = row.options.load;
  return row.plant + '\n' + std::to_string(static_cast<int>(o.up)) + '\n' + nlohmann::json(o.unit_to_m).dump() + '\n' +
         nlohmann::json(o.north_deg).dump() + '\n' + periodic_json(row.options.periodic).dump();
}

// Empties a row's folder: the previous run's files, complete or not, are not this row's.
void clear_row_directory(const std::string& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (ec) throw IoError("cannot clear '" + dir + "': " + ec.message());
}

class Runner {
 public:
  Runner(const std::vector<BatchRow>& rows, const BatchOptions& options, const BatchObserver& observer)
      : rows_(rows), options_(options), observer_(observer) {}

  BatchReport run() {
    const auto t0 = Clock::now();
    make_directories(options_.out_dir);
    const OutputLock lock(options_.out_dir);
    remove_stale_temporaries(options_.out_dir);
    report_.rows.resize(rows_.size());
    progress_.rows_total = rows_.size();

    // What is complete already, what fails before any work, what is to do.
    std::vector<std::size_t> pending;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const BatchRow& row = rows_[i];
      RowOutcome& o = report_.rows[i];
      o.row = row.row;
      o.id = row.id;
      o.plant = row.plant;
      o.part_of = row.part_of;
      o.parts = row.parts;
      if (!row.error.empty()) {
        fail(i, row.error);
        continue;
      }
      try {
        sources_.emplace(i, made_from_json(row_sources(row, digests_)));
      } catch (const InputError& e) {
        fail(i, e.what());
        continue;
      } catch (const IoError& e) {
        fail(i, e.what());
        continue;
      }
      if (row_is_complete(options_.out_dir, row.id, sources_.at(i))) {
        o.status = RowStatus::kSkipped;
        ++progress_.rows_skipped;
      } else {
        pending.push_back(i);
      }
    }
    progress_.rows_to_score = pending.size();
    start_ = Clock::now();
    notify();

    // Group the rows to do by plant, in order of first appearance.
    std::vector<std::string> plant_order;
    std::map<std::string, std::vector<std::size_t>> by_plant;
    for (std::size_t i : pending) {
      const std::string key = plant_key(rows_[i]);
      if (!by_plant.count(key)) plant_order.push_back(key);
      by_plant[key].push_back(i);
      if (rows_[i].weather) weathers_.count_use(weather_file_key(rows_[i].weather->file));
      else skies_.count_use(sky_request_key(rows_[i].sky));
    }
    for (const std::string& key : plant_order) score_plant_rows(by_plant[key]);

    write_tables();
    report_.skipped = progress_.rows_skipped;
    report_.skies_loaded = skies_.made();
    report_.weather_files_read = weathers_.made();
    report_.seconds = seconds_since(t0);
    report_.rays = progress_.rays;
    write_text_atomically((fs::path(options_.out_dir) / "batch.json").string(), batch_json(report_, options_));
    return report_;
  }

 private:
  void notify() {
    progress_.elapsed_seconds = seconds_since(start_);
    if (observer_.progress) observer_.progress(progress_);
  }

  void fail(std::size_t i, const std::string& reason) {
    RowOutcome& o = report_.rows[i];
    o.status = RowStatus::kFailed;
    o.reason = reason;
    ++report_.failed;
    ++progress_.rows_failed;
    // A failed row leaves nothing behind that could pass for its result.
    remove_manifest_entry(options_.out_dir, o.id);
    clear_row_directory(row_directory(options_.out_dir, o.id));
    if (observer_.failure) observer_.failure(o);
  }

  void score_plant_rows(const std::vector<std::size_t>& rows) {
    const BatchRow& first = rows_[rows.front()];
    PreparedPlant plant;
    std::string error;
    try {
      ++report_.plants_prepared;
      plant = load_plant(first.plant, first.options.load);
      build_scene(plant, first.options.periodic);
    } catch (const InputError& e) {
      error = e.what();
    } catch (const IoError& e) {
      error = e.what();
    } catch (const std::bad_alloc&) {
      error = "out of memory loading '" + first.plant + "'";
    }
    for (std::size_t i : rows) {
      const BatchRow& row = rows_[i];
      if (!error.empty()) fail(i, error);
      else if (row.weather) score_weather_row(i, plant);
      else score_row(i, plant);
      if (row.weather) weathers_.release(weather_file_key(row.weather->file));
      else skies_.release(sky_request_key(row.sky));
      ++progress_.rows_finished_of_to_score;
      notify();
    }
  }

  void score_row(std::size_t i, const PreparedPlant& plant) {
    const BatchRow& row = rows_[i];
    std::string error;
    const SkySource* sky = skies_.get(sky_request_key(row.sky), [&] { return load_sky(row.sky); }, error);
    if (!sky) return fail(i, error);
    PlantScore score;
    try {
      const std::vector<uint8_t> receiver = select_receivers(plant.mesh, row.options.receivers);
      const uint64_t rays_before = progress_.rays;
      const auto t0 = Clock::now();
      score = trace_plant(plant, receiver, *sky, row.options, [&](std::size_t done, std::size_t total) {
        progress_.current_row_fraction = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
        notify();
      });
      progress_.current_row_fraction = 0.0;
      progress_.rays = rays_before + score.flux.rays;
      progress_.trace_seconds += seconds_since(t0);
    } catch (const InputError& e) {
      return fail(i, e.what());
    } catch (const IoError& e) {
      return fail(i, e.what());
    } catch (const std::bad_alloc&) {
      return fail(i, "out of memory scoring '" + row.plant + "'");
    }
    write_row(i, score, *sky);
    report_.rows[i].status = RowStatus::kDone;
    ++report_.done;
    ++progress_.rows_done;
  }

  // A weather row: the file read once for every row that names it (with the same
  // reading options), the job writing straight into the row's folder as it goes. An
  // output that cannot be written (IoError) stops the run, as for other rows.
  void score_weather_row(std::size_t i, const PreparedPlant& plant) {
    const BatchRow& row = rows_[i];
    const WeatherRequest& request = *row.weather;
    std::string error;
    const WeatherSeries* weather =
        weathers_.get(weather_file_key(request.file), [&] { return read_weather_file(request.file); }, error);
    if (!weather) return fail(i, error);
    remove_manifest_entry(options_.out_dir, row.id);
    const std::string dir = row_directory(options_.out_dir, row.id);
    clear_row_directory(dir);
    WeatherJobResult job;
    try {
      const std::vector<std::size_t> steps = weather_window(*weather, request.from, request.to);
      const std::vector<uint8_t> receiver = select_receivers(plant.mesh, row.options.receivers);
      make_directories(dir);
      const auto t0 = Clock::now();
      job = run_weather_job(plant, receiver, *weather, steps, request.options, request.every, row.plant, dir,
                            fs::path(row.plant).stem().string());
      progress_.trace_seconds += seconds_since(t0);
    } catch (const InputError& e) {
      return fail(i, e.what());
    } catch (const std::bad_alloc&) {
      return fail(i, "out of memory scoring '" + row.plant + "' over " + request.file.path);
    }
    progress_.rays += job.score.rays;
    ManifestEntry entry;
    entry.row = row.row;
    entry.id = row.id;
    entry.made_from = sources_.at(i);
    for (const std::string& path : job.files())
      entry.outputs.push_back({fs::path(path).filename().string(), digest_file(path)});
    write_manifest_entry(options_.out_dir, entry);
    report_.rows[i].status = RowStatus::kDone;
    ++report_.done;
    ++progress_.rows_done;
  }

  // The row's outputs, then its manifest entry: the entry is what makes the row complete.
  void write_row(std::size_t i, const PlantScore& score, const SkySource& sky) {
    const BatchRow& row = rows_[i];
    remove_manifest_entry(options_.out_dir, row.id);
    const std::string dir = row_directory(options_.out_dir, row.id);
    clear_row_directory(dir);
    ScoreOutputOptions out;
    out.out_dir = dir;
    out.stem = fs::path(row.plant).stem().string();
    if (row.render) {
      out.view = *row.render;
      out.render = (fs::path(dir) / (out.stem + "." + picture_extension(row.render_format))).string();
      out.render_format = row.render_format;
    }
    ManifestEntry entry;
    entry.row = row.row;
    entry.id = row.id;
    entry.made_from = sources_.at(i);
    for (const std::string& path : write_score_outputs(score, sky, row.options, out))
      entry.outputs.push_back({fs::path(path).filename().string(), digest_file(path)});
    write_manifest_entry(options_.out_dir, entry);
  }

  void write_tables() {
    std::string leaves = batch_leaves_header();
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const RowOutcome& o = report_.rows[i];
      // A weather row has no leaves table: its tables are in its folder (docs/batch.md).
      if (o.status == RowStatus::kFailed || rows_[i].weather) continue;
      const std::string stem = fs::path(rows_[i].plant).stem().string();
      leaves += batch_leaves_lines(o.row, o.id, (fs::path(row_directory(options_.out_dir, o.id)) / (stem + ".leaves.csv")).string());
    }
    const fs::path out(options_.out_dir);
    write_text_atomically((out / "leaves.csv").string(), leaves);
    write_text_atomically((out / "failures.csv").string(), failures_csv(report_.rows));
  }

  const std::vector<BatchRow>& rows_;
  const BatchOptions& options_;
  const BatchObserver& observer_;
  BatchReport report_;
  BatchProgress progress_;
  Clock::time_point start_ = Clock::now();
  DigestCache digests_;
  SharedCache<SkySource> skies_;
  SharedCache<WeatherSeries> weathers_;
  std::map<std::size_t, std::string> sources_;  // row index → made_from_json
};

}  // namespace

const char* row_status_name(RowStatus s) {
  switch (s) {
    case RowStatus::kSkipped: return "skipped";
    case RowStatus::kDone: return "done";
    case RowStatus::kFailed: return "failed";
  }
  return "?";
}

std::string row_parameters_json(const BatchRow& row) {
  const ScoreOptions& o = row.options;
  nlohmann::ordered_json j;
  // A weather row's sky is the weather's: its request replaces the sky's.
  if (row.weather) j["weather"] = nlohmann::json::parse(weather_request_json(*row.weather));
  else j["sky"] = sky_request_key(row.sky);
  j["scoring"] = {{"samples", o.flux.samples},
                  {"sides", o.flux.sides == Sides::kTwo ? "two" : "front"},
                  {"ray_offset_m", o.flux.ray_offset_m},
                  {"receivers", o.receivers},
                  {"up", o.load.up == MeshLoadOptions::Up::kZ ? "z" : "y"},
                  {"unit_to_m", o.load.unit_to_m},
                  {"north_deg", o.load.north_deg}};
  // Every option that changes the numbers, so that a changed one redoes the row.
  if (o.periodic) j["scoring"]["periodic"] = periodic_json(o.periodic);
  if (o.scatter)  // the optics file itself is an input (row_sources): its bytes redo the row
    j["scoring"]["scatter"] = {{"optics", o.scatter->optics.path},
                               {"rays_per_face", o.scatter->rays_per_face},
                               {"max_bounces", o.scatter->max_bounces},
                               {"tolerance", o.scatter->tolerance}};
  if (o.refine)
    j["scoring"]["refine"] = {{"tolerance", o.refine->tolerance},
                              {"top_faces", o.refine->top_faces},
                              {"coherent_from_faces", o.refine->coherent_from_faces}};
  if (row.render)
    j["render"] = {{"azimuth_deg", row.render->azimuth_deg}, {"elevation_deg", row.render->elevation_deg},
                   {"width", row.render->width}, {"height", row.render->height}};
  // Only a format other than PNG is named, so that PNG rows of older runs stay complete.
  if (row.render && row.render_format != PictureFormat::kPng) j["render"]["format"] = picture_extension(row.render_format);
  return j.dump();
}

BatchReport run_batch(const std::vector<BatchRow>& rows, const BatchOptions& options, const BatchObserver& observer) {
  return Runner(rows, options, observer).run();
}

}  // namespace skyleaf

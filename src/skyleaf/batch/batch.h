#pragma once
/// Running a list of scoring jobs (`skyleaf batch`, docs/batch.md): each row is what
/// `skyleaf score PLANT … -o OUT/rows/<id>` would do alone, with the shared work done
/// once (each distinct sky computed or read once; each plant loaded and its Embree scene
/// built once for all of its rows), complete rows skipped on a rerun (batch_manifest.h)
/// and bad rows recorded instead of stopping the run.
#include "skyleaf/report/plant_render.h"
#include "skyleaf/score/score.h"
#include "skyleaf/score/weather_job.h"
#include "skyleaf/sky/sky_source.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace skyleaf {

/// One job, resolved by the caller (the CLI parses the cells with its own flags).
struct BatchRow {
  std::size_t row = 0;  ///< 1-based data row of the jobs file
  std::string id;       ///< a plain name: the row's folder OUT/rows/<id>
  std::string plant;    ///< the plant file, as `skyleaf score` would be given it
  /// Non-empty: the row is bad (its cells did not parse); recorded as a failure with
  /// this reason, nothing else of the row is used.
  std::string error;
  SkyRequest sky;  ///< unused by a weather row
  /// Set: a weather row (`skyleaf score PLANT --weather FILE`): it writes the four
  /// weather files (weather_job.h) instead of the leaves table, PLY and summary.
  std::optional<WeatherRequest> weather;
  /// Non-empty: the row is a part (a window) of the whole weather run of this name,
  /// which `skyleaf merge` joins from its parts (docs/batch.md); `parts` rows of the
  /// jobs file are parts of it.
  std::string part_of;
  std::size_t parts = 0;
  ScoreOptions options;
  /// Set: also render OUT/rows/<id>/<stem>.png (or .svg, .pdf: render_format) from this
  /// view (`skyleaf score --render`).
  std::optional<PlantView> render;
  PictureFormat render_format = PictureFormat::kPng;
};

enum class RowStatus {
  kSkipped,  ///< complete from an earlier run: nothing done
  kDone,     ///< scored in this run
  kFailed,   ///< bad input: see the reason
};

const char* row_status_name(RowStatus status);

struct RowOutcome {
  std::size_t row = 0;
  std::string id;
  std::string plant;
  RowStatus status = RowStatus::kFailed;
  std::string reason;  ///< for kFailed
  std::string part_of;    ///< BatchRow::part_of
  std::size_t parts = 0;  ///< BatchRow::parts
};

/// Where a run is, for a progress display.
struct BatchProgress {
  std::size_t rows_total = 0;  ///< rows of this run (this shard)
  std::size_t rows_skipped = 0, rows_done = 0, rows_failed = 0;
  std::size_t rows_to_score = 0;  ///< rows that were not complete at the start
  std::size_t rows_finished_of_to_score = 0;  ///< of those, rows done or failed so far
  double current_row_fraction = 0.0;  ///< share of the current row's lights traced
  uint64_t rays = 0;                  ///< shadow rays cast so far
  double trace_seconds = 0.0;         ///< wall time spent tracing them
  double elapsed_seconds = 0.0;       ///< since the scoring started (after the checks)
};

/// Callbacks of a run; each may be empty. The library never prints.
struct BatchObserver {
  std::function<void(const BatchProgress&)> progress;  ///< after each row and each light
  std::function<void(const RowOutcome&)> failure;      ///< once per failed row
};

struct BatchOptions {
  std::string out_dir;
  std::string jobs_path;  ///< for batch.json
  std::string shard;      ///< "K/N" for batch.json
};

struct BatchReport {
  std::vector<RowOutcome> rows;  ///< in the order given
  std::size_t skipped = 0, done = 0, failed = 0;
  uint64_t rays = 0;
  double seconds = 0.0;
  std::size_t skies_loaded = 0;     ///< distinct skies computed or read
  std::size_t weather_files_read = 0;  ///< distinct (weather file, reading options) read
  std::size_t plants_prepared = 0;  ///< plants loaded and their scenes built
};

/// Runs `rows` (jobs-file order) into options.out_dir: OUT/rows/<id>/ (what `skyleaf
/// score` writes), OUT/manifest/<id>.json, then OUT/leaves.csv (every complete row),
/// OUT/failures.csv and OUT/batch.json. Holds an exclusive lock on OUT/.lock for the
/// whole run and first deletes the temporary files killed runs left in OUT.
/// Bad input of a row (InputError, an unreadable plant, no memory for it) fails that
/// row only. Throws InputError if OUT is locked by another run, IoError when an
/// output cannot be written (the run stops: later rows would fail the same way).
BatchReport run_batch(const std::vector<BatchRow>& rows, const BatchOptions& options,
                      const BatchObserver& observer = {});

/// The parameters of a row that its outputs depend on besides the input files, as one
/// JSON object (the sky request key and the scoring options), for the manifest.
std::string row_parameters_json(const BatchRow& row);

}  // namespace skyleaf

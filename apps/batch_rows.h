#pragma once
/// The rows of a jobs file as `skyleaf score` command lines: each non-empty cell but
/// `plant` and `id` becomes `--<column>=<cell>` and is parsed by the very flags of
/// `skyleaf score` (add_sky_flags, add_score_flags, --sky), so a row means exactly what
/// that command line means, with the same validation and defaults.
#include <skyleaf/batch/batch.h>
#include <skyleaf/batch/jobs_file.h>

#include <string>
#include <vector>

namespace skyleaf::cli {

/// The columns a jobs file may have besides `plant` and `id`: `sky`, the long flags of
/// score's sky, scoring and mesh options without the dashes, `render` (true/false: the
/// picture OUT/rows/<id>/<stem>.png), `view` and `format` (png, svg or pdf).
std::vector<std::string> batch_columns();

/// One row, resolved. Bad cells do not throw: they set BatchRow::error to a message
/// naming the jobs file and line, so that the row fails and the others go on.
BatchRow resolve_batch_row(const JobsFile& jobs, const JobsRow& row);

}  // namespace skyleaf::cli

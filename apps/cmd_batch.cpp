// `skyleaf batch`: a jobs file of plants × skies scored into one resumable output folder.
#include "batch_rows.h"
#include "commands.h"

#include <skyleaf/batch/batch.h>
#include <skyleaf/core/error.h>
#include <skyleaf/batch/jobs_file.h>
#include <skyleaf/batch/shard.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>

namespace skyleaf::cli {
namespace {

struct BatchArgs {
  std::string jobs;
  std::string output;
  std::string shard = "1/1";
  bool quiet = false;
};

// One progress line at most every two seconds: rows, ray rate, time left.
class BatchProgressLine {
 public:
  BatchProgressLine(std::ostream& err, bool quiet) : err_(err), quiet_(quiet) {}
  void operator()(const BatchProgress& p) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const bool finished = p.rows_finished_of_to_score == p.rows_to_score;
    if (now - last_ < std::chrono::seconds(2) && !(finished && !reported_end_)) return;
    if (p.elapsed_seconds < 2.0 && !finished) return;
    last_ = now;
    reported_end_ = finished;
    char line[256];
    const double worked = static_cast<double>(p.rows_finished_of_to_score) + p.current_row_fraction;
    const double rate = p.trace_seconds > 0.0 ? static_cast<double>(p.rays) / p.trace_seconds / 1e6 : 0.0;
    std::snprintf(line, sizeof line, "  batch: %zu/%zu rows (%zu skipped, %zu done, %zu failed), %.2f Mrays/s",
                  p.rows_skipped + p.rows_done + p.rows_failed, p.rows_total, p.rows_skipped, p.rows_done,
                  p.rows_failed, rate);
    err_ << line;
    if (!finished && worked > 0.0)
      err_ << ", about "
           << static_cast<long>(p.elapsed_seconds * (static_cast<double>(p.rows_to_score) - worked) / worked)
           << " s left";
    err_ << "\n";
  }

 private:
  std::ostream& err_;
  bool quiet_;
  bool reported_end_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now() - std::chrono::seconds(10);
};

void run_batch_command(const BatchArgs& a, std::ostream& err) {
  const Shard shard = parse_shard(a.shard);
  const JobsFile jobs = read_jobs_file(a.jobs);
  require_known_columns(jobs, batch_columns());
  const std::map<std::string, std::size_t> parts = part_groups(jobs);  // over the whole file, in every shard
  std::vector<BatchRow> rows;
  for (std::size_t i = 0; i < jobs.rows.size(); ++i)
    if (in_shard(shard, i)) {
      rows.push_back(resolve_batch_row(jobs, jobs.rows[i]));
      if (!rows.back().part_of.empty()) rows.back().parts = parts.at(rows.back().part_of);
    }

  BatchOptions options;
  options.out_dir = a.output;
  options.jobs_path = a.jobs;
  options.shard = shard_name(shard);
  BatchProgressLine progress(err, a.quiet);
  BatchObserver observer;
  observer.progress = [&](const BatchProgress& p) { progress(p); };
  observer.failure = [&](const RowOutcome& o) {
    err << "skyleaf batch: row " << o.row << " (" << o.id << ") failed: " << o.reason << "\n";
  };
  const BatchReport report = run_batch(rows, options, observer);
  if (!a.quiet)
    err << "skyleaf batch: " << report.skipped << " skipped, " << report.done << " done, " << report.failed
        << " failed of " << report.rows.size() << " rows (shard " << options.shard << " of " << jobs.rows.size()
        << "); " << report.rays << " rays in " << report.seconds << " s; wrote " << a.output << "/leaves.csv\n";
  if (report.failed > 0)
    throw InputError(std::to_string(report.failed) + " of " + std::to_string(report.rows.size()) +
                     " rows failed; see " + a.output + "/failures.csv");
}

}  // namespace

void add_batch_command(CLI::App& app, Command& command) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* sub = app.add_subcommand(
      "batch", "score a jobs file (plant × sky per row) into one resumable output folder (docs/batch.md)");
  sub->add_option("jobs", args->jobs, "CSV: header row; columns plant, sky or the sky flags, any score option, id")
      ->required();
  sub->add_option("-o,--output", args->output, "output folder (rows/, manifest/, leaves.csv, failures.csv)")
      ->required();
  sub->add_option("--shard", args->shard, "K/N: take the rows whose 0-based index i has i mod N == K-1");
  sub->add_flag("--quiet,-q", args->quiet, "print nothing but failures");
  sub->callback([args, &command] {
    command.action = [args](std::ostream&, std::ostream& err) { run_batch_command(*args, err); };
  });
}

}  // namespace skyleaf::cli

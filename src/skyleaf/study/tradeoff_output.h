#pragma once
/// What `skyleaf study` writes for a TradeoffStudy: a CSV with one row per point, a
/// Markdown report, a JSON summary and a picture (PNG, SVG or PDF) of error against time (median, p95 and
/// total canopy error, one panel each) with the Pareto fronts marked and the
/// baselines as points of their own.
#include "skyleaf/report/canvas.h"
#include "skyleaf/study/tradeoff_study.h"

#include <string>
#include <vector>

namespace skyleaf {

/// Header then one row per point: family,label,lights,samples,steps,traced_lights,
/// rays,sky_s,trace_s,seconds,median,p95,max,total,leaves_compared,leaves_excluded,
/// pareto_median,pareto_p95. Errors are fractions (0.01 = 1 %).
std::string tradeoff_csv(const TradeoffStudy& study);

/// The report: plant, sky, reference, then a table of every point (front points in
/// bold) and the skipped grid points.
std::string tradeoff_markdown(const TradeoffStudy& study);

/// The same facts as JSON (for the error model and for scripts).
std::string tradeoff_json(const TradeoffStudy& study);

/// Three log–log panels of error (median, p95, |total|) against seconds.
/// Side by side on one page, each panel a vector chart.
Canvas tradeoff_plot(const TradeoffStudy& study);

/// Writes DIR/STEM_study.{csv,md,json} and the picture DIR/STEM_study.{png,svg,pdf}
/// atomically; returns the paths.
std::vector<std::string> write_tradeoff_outputs(const TradeoffStudy& study, const std::string& dir,
                                                const std::string& stem,
                                                PictureFormat picture_format = PictureFormat::kPng);

}  // namespace skyleaf

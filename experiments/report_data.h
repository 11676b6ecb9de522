// What `surfelgrasp report` reads: the result trees written by
// `surfelgrasp experiment` / `merge` (experiments/RESULTS_FORMAT.md, format
// 1). Per run it keeps the run description (run.json), the per-frame
// counts (frames.csv) and the statistics (aggregate.csv); the report builds
// every table and plot from these, never from numbers of its own.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/status.h"

namespace sg::experiments::report {

// One row of aggregate.csv (RESULTS_FORMAT.md §6). Accuracies and fractions
// are in [0, 1].
struct AggregateRow {
  std::string metric;  // e.g. "osd_part_precision"
  std::string group;   // "all", "category:<name>", "folds:image-wise", ...
  std::string over;    // "frames", "objects", "boxes", "categories", "folds"
  int n = 0;
  double mean = 0.0;
  double std = 0.0;
  std::optional<double> ci_low, ci_high;  // absent for folds / categories
  double min = 0.0, max = 0.0;
};

// The dataset of a run, from run.json "dataset".
struct RunDataset {
  std::string kind;   // osd, cornell, wrgbd (or the generated kind's layout)
  std::string name;   // {dataset} token: osd, synthosd, ...
  std::string split;  // learn, test, all, scenes
  std::string level;  // part, object, patch
  std::string root;
  bool fallback = false;        // generated because the real root is absent
  std::string fallback_reason;  // why (empty unless fallback)
  bool generated = false;       // generated data (fallback or kind synthetic)
  int frames_total = 0;         // frames of the dataset
  int frames_selected = 0;      // frames the run was asked to process

  // "osd-learn", "synthosd-learn".
  std::string Id() const { return name + "-" + split; }
};

struct RunData {
  std::string dir;         // the run directory
  std::string experiment;  // experiment name (run.json "experiment")
  std::string run;         // run directory name
  std::string method;      // method_registry name
  std::string label;       // method label ({method} token)
  RunDataset dataset;
  std::map<std::string, std::string> sweep;  // swept key -> value
  std::string git_revision;
  double confidence = 0.95;  // bootstrap confidence of the CIs (config.yaml)

  // From frames.csv.
  int frames = 0;         // finished frames (ok + failed)
  int frames_failed = 0;  // status "failed"
  // Sum over ok frames of the GT object counts per frames.csv column
  // (osd_part_gt_objects, osd_object_gt_objects, wrgbd_gt_boxes) that has
  // at least one non-empty cell.
  std::map<std::string, long long> gt_objects;
  // Cornell: distinct object ids over the frames' result.json (0 if none).
  int cornell_objects = 0;

  std::vector<AggregateRow> aggregate;

  // The row of (metric, group, over); nullptr when absent. An empty `over`
  // matches the first row of (metric, group).
  const AggregateRow* Find(const std::string& metric,
                           const std::string& group = "all",
                           const std::string& over = "") const;
  // Every "category:<name>" group of `metric` with `over`, ascending.
  std::vector<std::string> Categories(const std::string& metric,
                                      const std::string& over) const;
};

struct ResultsData {
  std::vector<std::string> sources;      // the directories given
  std::vector<RunData> runs;             // in source order, then run order
  std::vector<std::string> experiments;  // experiment names, first seen order
  // Methods an experiment skipped (--skip-unavailable; experiment.json
  // "skipped_methods"): "<experiment>: <label> (<name>): <reason>".
  std::vector<std::string> skipped_methods;
};

// Loads one or more result directories. Each is an experiment tree (with
// experiment.json; its "runs" list names the run directories) or a single
// run directory (with run.json). Fails with a message naming the directory
// or file and the problem when a directory does not exist, is neither, or a
// listed run lacks run.json, frames.csv or aggregate.csv, when a CSV lacks
// a column of the format or has a malformed number, when a file's "format"
// is not 1, or when the same run of the same experiment appears twice (merge
// shards with `surfelgrasp merge` first).
Status LoadResults(const std::vector<std::string>& dirs, ResultsData* data);

// Loads one run directory (run.json, frames.csv, aggregate.csv).
Status LoadRun(const std::string& run_dir, RunData* run);

}  // namespace sg::experiments::report

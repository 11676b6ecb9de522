// `surfelgrasp reproduce [--quick] --out DIR`: the paper's Fig. 6 and
// Tables 1-3 in one command. Runs `surfelgrasp experiment` on the four
// configs (experiments/configs/fig6.yaml, table1_wrgbd.yaml,
// table2_osd.yaml, table3_cornell.yaml) into DIR/<config name>/, then
// writes the report into DIR/report/ (experiments/report.h).
//
// Each experiment runs as a child `surfelgrasp experiment` process, through
// the stable CLI contract of experiments/RESULTS_FORMAT.md, with
// --skip-unavailable (a planned baseline that is not built yet is skipped
// and listed in experiment.json, not fatal). A dataset whose real root is
// absent falls back to generated data (the runner's rule), and the report
// marks it. Rerunning into the same DIR resumes: finished frames are kept.
//
// --quick: every sweep is thinned to `quick_sweep_points` values (first,
// last and evenly spaced between, in the config's order), written to
// DIR/quick-configs/<name>.yaml, and each experiment runs on at most the
// config's quick frame count (QuickMaxFrames), so the whole command
// finishes within 10 minutes on 2 cores.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "algorithms/core/status.h"
#include "experiments/report.h"

namespace sg::experiments::report {

// The configs `reproduce` runs, in order (file stems in configs_dir).
const std::vector<std::string>& ReproduceConfigs();

// --quick frames per config, picked evenly over each dataset: 9 for fig6
// (all four OSD categories), 6 for table1_wrgbd (the whole generated
// fallback), 15 for table2_osd, 15 for table3_cornell (3 images per fold).
int QuickMaxFrames(const std::string& config);

struct ReproduceOptions {
  std::string binary;       // the surfelgrasp executable (for `experiment`)
  std::string configs_dir;  // <source>/experiments/configs
  std::string out_dir;      // created
  int jobs = 1;             // --jobs of each experiment, >= 1
  bool quick = false;
  int quick_sweep_points = 4;  // >= 2
  std::string data_root;       // --data-root of each experiment; empty: the
                               // configs' data_root / $SG_DATA_ROOT
  ReportOptions report;        // paths and plot settings; results_dirs and
                               // out_dir are set by Reproduce

  bool IsValid(std::string* why) const;
};

// Thins every `methods[i].sweep.<key>` list of the YAML config `yaml` to at
// most `points` values (indices round(k (n - 1) / (points - 1))) and
// returns the re-emitted YAML. Fails naming `source` on a YAML error or
// points < 2.
Status ThinSweeps(const std::string& yaml, const std::string& source,
                  int points, std::string* thinned);

// Runs the four experiments and the report, then copies the provenance
// (resolved configs, experiment.json, run.json files, reproduce.json with
// the wall time per experiment) into DIR/report/provenance/; progress lines
// go to `log`
// (the children's own output is passed through). Fails on the first
// experiment that exits non-zero (naming its config and exit code), then
// on a failed report.
Status Reproduce(const ReproduceOptions& options, std::ostream& log,
                 ReportSummary* summary);

}  // namespace sg::experiments::report

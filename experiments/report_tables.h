// The paper's Tables 1-3 (and a per-category table for OSD) built from
// loaded results, with the paper's reported numbers beside ours:
//
//   table1_wrgbd          objects detected per WRGBD category (%), Table 1
//   table2_osd            OSD object precision / recall (%), Table 2
//   table2_osd_categories the same per OSD scene category (no paper numbers)
//   table3_cornell        Cornell distance / orientation accuracy (%),
//                         mean ± std over folds, Table 3
//
// Rows: each paper method in the paper's order, each followed by our runs
// of the method that corresponds to it (PaperCounterpart), then our other
// runs (baselines) in result order. Cells of ours are "mean [ci_low,
// ci_high]" in percent (Table 3: "mean ± std [ci_low, ci_high]", ± over
// folds as in the paper, the CI over images); "—" where a value does not
// exist. Each row of ours names its dataset ("[generated fallback]" when the
// real dataset was absent), frames and GT objects. The shared cells are in
// experiments/report_cells.h.
#pragma once

#include <string>

#include "experiments/report_cells.h"
#include "experiments/report_data.h"
#include "experiments/report_paper.h"
#include "experiments/report_table.h"

namespace sg::experiments::report {

// Whether any run has the metrics of the table.
bool HasTable1(const ResultsData& data);
bool HasTable2(const ResultsData& data);
bool HasTable3(const ResultsData& data);

ReportTable BuildTable1(const ResultsData& data, const ReportedNumbers& paper);
ReportTable BuildTable2(const ResultsData& data, const ReportedNumbers& paper);
ReportTable BuildOsdCategoryTable(const ResultsData& data);
ReportTable BuildTable3(const ResultsData& data, const ReportedNumbers& paper);

}  // namespace sg::experiments::report

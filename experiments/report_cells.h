// The cells and notes the report's tables share (experiments/report_tables.h
// builds the tables from them): number formats, the dataset / method /
// frames cells of a run, the dataset notes under a table, and the row
// order "each paper method, then our runs of its counterpart, then our
// other runs".
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "experiments/report_data.h"
#include "experiments/report_paper.h"
#include "experiments/report_table.h"

namespace sg::experiments::report {

// The cell for a value that does not exist.
inline constexpr const char* kNoValue = "—";

// `value` with `decimals` digits ("93.50").
std::string FixedNumber(double value, int decimals);
// 100 * fraction with `decimals` digits ("93.5").
std::string FormatPercent(double fraction, int decimals);
// "mean [ci_low, ci_high]" in percent, "mean" without a CI, kNoValue for
// nullptr.
std::string FormatPercentCi(const AggregateRow* row, int decimals);
// The dataset id with a mark for generated data: "osd-learn",
// "synthosd-learn [generated fallback]", "synthosd-learn [generated]".
std::string DatasetCell(const RunDataset& dataset);
// The method label with its sweep point: "slic (slic.region_size_px=20)".
std::string MethodCell(const RunData& run);
// Ok frames, with the failed ones: "45", "44 (+1 failed)".
std::string FramesCell(const RunData& run);
// The GT object count of `column` (RunData::gt_objects), kNoValue if none.
std::string ObjectsCell(const RunData& run, const std::string& column);

// The bootstrap confidence levels of `runs`: "95%", "90%/95%".
std::string ConfidenceText(const std::vector<const RunData*>& runs);
// One note per distinct dataset of `runs` (size, GT level, root); generated
// data is flagged loudly, since its numbers do not compare with the paper's.
std::vector<std::string> DatasetNotes(const std::vector<const RunData*>& runs);

// Our rows of one run (a run may give several, e.g. one per GT level).
using RowFn =
    std::function<std::vector<std::vector<std::string>>(const RunData&)>;

// Appends the paper's rows, each followed by our runs of its counterpart
// method (PaperCounterpart), then our remaining runs with the metric.
// Returns the runs used.
std::vector<const RunData*> AppendRows(
    const ResultsData& data, const ReportedTable& paper,
    const std::function<bool(const RunData&)>& has_metric,
    const std::function<std::vector<std::string>(const ReportedRow&)>&
        paper_row,
    const RowFn& our_rows, ReportTable* table);

// "paper/reported/<file>": the repository path, not this machine's.
std::string PaperSource(const ReportedTable& t);
// The paper's value of (row, column) with `decimals` digits, or kNoValue.
std::string PaperValue(const ReportedTable& t, const ReportedRow& row,
                       const std::string& column, int decimals);
// "box_like" -> "Box Like" (a category id as a column title).
std::string Title(const std::string& id);
// `left` left-aligned columns, the rest of `total` right-aligned.
std::vector<CellAlign> Aligns(std::size_t left, std::size_t total);

}  // namespace sg::experiments::report

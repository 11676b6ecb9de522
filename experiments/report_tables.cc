#include "experiments/report_tables.h"

#include <string>
#include <vector>

namespace sg::experiments::report {

bool HasTable1(const ResultsData& data) {
  for (const RunData& r : data.runs) {
    if (r.Find("wrgbd_category_average")) return true;
  }
  return false;
}

bool HasTable2(const ResultsData& data) {
  for (const RunData& r : data.runs) {
    if (r.Find("osd_part_precision", "all", "objects") ||
        r.Find("osd_object_precision", "all", "objects")) {
      return true;
    }
  }
  return false;
}

bool HasTable3(const ResultsData& data) {
  for (const RunData& r : data.runs) {
    if (r.Find("cornell_point")) return true;
  }
  return false;
}

ReportTable BuildTable1(const ResultsData& data, const ReportedNumbers& paper) {
  const ReportedTable& p = paper.table1;
  std::vector<std::string> categories;  // the paper's, then any of ours
  for (const std::string& c : p.columns) {
    if (c != "average") categories.push_back(c);
  }
  for (const RunData& run : data.runs) {
    for (const std::string& c : run.Categories("wrgbd_detected", "boxes")) {
      bool known = false;
      for (const std::string& k : categories) known = known || k == c;
      if (!known) categories.push_back(c);
    }
  }
  ReportTable t;
  t.id = "table1_wrgbd";
  t.title = "Table 1. Object segmentation on WRGBD: objects detected (%)";
  t.columns = {"Method", "Numbers", "Dataset", "Frames", "Objects"};
  for (const std::string& c : categories) t.columns.push_back(Title(c));
  t.columns.push_back("Average");
  t.align = Aligns(3, t.columns.size());
  auto paper_row = [&](const ReportedRow& row) {
    std::vector<std::string> cells = {ReportedMethodName(row.method), "paper",
                                      "WRGBD scenes", kNoValue, kNoValue};
    for (const std::string& c : categories) {
      cells.push_back(PaperValue(p, row, c, 1));
    }
    cells.push_back(PaperValue(p, row, "average", 1));
    return cells;
  };
  auto our_rows = [&](const RunData& run) {
    std::vector<std::string> cells = {MethodCell(run), "ours",
                                      DatasetCell(run.dataset), FramesCell(run),
                                      ObjectsCell(run, "wrgbd_gt_boxes")};
    for (const std::string& c : categories) {
      cells.push_back(FormatPercentCi(
          run.Find("wrgbd_detected", "category:" + c, "boxes"), 1));
    }
    cells.push_back(FormatPercentCi(
        run.Find("wrgbd_category_average", "all", "categories"), 1));
    return std::vector<std::vector<std::string>>{cells};
  };
  const auto used = AppendRows(
      data, p,
      [](const RunData& r) { return r.Find("wrgbd_category_average"); },
      paper_row, our_rows, &t);
  t.notes = {"Paper: Asif et al., ECCV 2014, Table 1 (" + PaperSource(p) + ").",
             "Ours: percentage of GT boxes detected (IoU >= threshold) per "
             "category, " +
                 ConfidenceText(used) +
                 " bootstrap CI over boxes in brackets; Average = mean of the "
                 "category percentages. Objects = GT boxes."};
  for (const std::string& n : DatasetNotes(used)) t.notes.push_back(n);
  return t;
}

namespace {

const char* const kOsdLevels[] = {"object", "part"};

bool HasOsd(const RunData& r) {
  for (const char* level : kOsdLevels) {
    if (r.Find(std::string("osd_") + level + "_precision", "all", "objects")) {
      return true;
    }
  }
  return false;
}

std::string OsdCiNote(const std::vector<const RunData*>& used) {
  return "Ours: mean over all GT objects of all frames (Richtsfeld et al.), " +
         ConfidenceText(used) +
         " bootstrap CI over objects in brackets. Level object = OSD's object "
         "masks (the paper's protocol); part = mOSD parts (model-free "
         "protocol). Objects = GT objects scored.";
}

}  // namespace

ReportTable BuildTable2(const ResultsData& data, const ReportedNumbers& paper) {
  const ReportedTable& p = paper.table2;
  ReportTable t;
  t.id = "table2_osd";
  t.title = "Table 2. Object segmentation on OSD: precision and recall (%)";
  t.columns = {"Method", "Numbers", "Dataset",       "Level",
               "Frames", "Objects", "Precision (%)", "Recall (%)"};
  t.align = Aligns(4, t.columns.size());
  auto paper_row = [&](const ReportedRow& row) {
    return std::vector<std::string>{ReportedMethodName(row.method),
                                    "paper",
                                    "OSD",
                                    "object",
                                    kNoValue,
                                    kNoValue,
                                    PaperValue(p, row, "precision", 2),
                                    PaperValue(p, row, "recall", 2)};
  };
  auto our_rows = [&](const RunData& run) {
    std::vector<std::vector<std::string>> rows;
    for (const char* level : kOsdLevels) {
      const std::string prefix = std::string("osd_") + level;
      const AggregateRow* precision =
          run.Find(prefix + "_precision", "all", "objects");
      if (precision == nullptr) continue;
      rows.push_back(
          {MethodCell(run), "ours", DatasetCell(run.dataset), level,
           FramesCell(run), std::to_string(precision->n),
           FormatPercentCi(precision, 2),
           FormatPercentCi(run.Find(prefix + "_recall", "all", "objects"), 2)});
    }
    return rows;
  };
  const auto used = AppendRows(data, p, HasOsd, paper_row, our_rows, &t);
  t.notes = {"Paper: Asif et al., ECCV 2014, Table 2 (" + PaperSource(p) + ").",
             OsdCiNote(used)};
  for (const std::string& n : DatasetNotes(used)) t.notes.push_back(n);
  return t;
}

ReportTable BuildOsdCategoryTable(const ResultsData& data) {
  ReportTable t;
  t.id = "table2_osd_categories";
  t.title = "OSD per scene category: precision and recall (%)";
  t.columns = {"Category", "Method",  "Dataset",       "Level",
               "Frames",   "Objects", "Precision (%)", "Recall (%)"};
  t.align = Aligns(4, t.columns.size());
  std::vector<const RunData*> used;
  for (const RunData& run : data.runs) {
    if (!HasOsd(run)) continue;
    used.push_back(&run);
    for (const char* level : kOsdLevels) {
      const std::string prefix = std::string("osd_") + level;
      for (const std::string& c :
           run.Categories(prefix + "_precision", "objects")) {
        const std::string group = "category:" + c;
        const AggregateRow* precision =
            run.Find(prefix + "_precision", group, "objects");
        const AggregateRow* frames =
            run.Find(prefix + "_precision", group, "frames");
        t.rows.push_back(
            {c, MethodCell(run), DatasetCell(run.dataset), level,
             frames ? std::to_string(frames->n) : kNoValue,
             std::to_string(precision->n), FormatPercentCi(precision, 2),
             FormatPercentCi(run.Find(prefix + "_recall", group, "objects"),
                             2)});
      }
    }
  }
  t.notes = {"The paper reports no per-category numbers.", OsdCiNote(used)};
  for (const std::string& n : DatasetNotes(used)) t.notes.push_back(n);
  return t;
}

namespace {

// "mean ± std [ci_low, ci_high]": ± over folds, the CI over images.
std::string FoldCell(const RunData& run, const std::string& metric,
                     const std::string& folds) {
  const AggregateRow* all = run.Find(metric, "all", "frames");
  const AggregateRow* f =
      folds.empty() ? nullptr : run.Find(metric, "folds:" + folds, "folds");
  if (f == nullptr) return FormatPercentCi(all, 1);
  std::string cell =
      FormatPercent(f->mean, 1) + " ± " + FormatPercent(f->std, 1);
  if (all && all->ci_low && all->ci_high) {
    cell += " [" + FormatPercent(*all->ci_low, 1) + ", " +
            FormatPercent(*all->ci_high, 1) + "]";
  }
  return cell;
}

std::string PaperMeanStd(const ReportedTable& p, const ReportedRow& row,
                         const std::string& metric) {
  const double* mean = p.Value(row.method, metric + "_mean");
  const double* std = p.Value(row.method, metric + "_std");
  if (mean == nullptr) return kNoValue;
  return FixedNumber(*mean, 1) + (std ? " ± " + FixedNumber(*std, 1) : "");
}

}  // namespace

ReportTable BuildTable3(const ResultsData& data, const ReportedNumbers& paper) {
  const ReportedTable& p = paper.table3;
  ReportTable t;
  t.id = "table3_cornell";
  t.title =
      "Table 3. Grasp selection on Cornell: accuracy of the top grasp (%)";
  t.columns = {"Method",       "Numbers",         "Dataset",
               "Images",       "Objects",         "Folds",
               "Distance (%)", "Orientation (%)", "Rectangle (%)"};
  t.align = Aligns(3, t.columns.size());
  auto paper_row = [&](const ReportedRow& row) {
    // Sec. 4.1: "1035 images of 280 different objects".
    return std::vector<std::string>{ReportedMethodName(row.method),
                                    "paper",
                                    "Cornell",
                                    "1035",
                                    "280",
                                    kNoValue,
                                    PaperMeanStd(p, row, "distance"),
                                    PaperMeanStd(p, row, "orientation"),
                                    kNoValue};
  };
  auto our_rows = [&](const RunData& run) {
    std::vector<std::string> splits;
    for (const char* s : {"image-wise", "object-wise"}) {
      if (run.Find("cornell_point", std::string("folds:") + s, "folds")) {
        splits.push_back(s);
      }
    }
    if (splits.empty()) splits.push_back("");
    std::vector<std::vector<std::string>> rows;
    for (const std::string& s : splits) {
      rows.push_back(
          {MethodCell(run), "ours", DatasetCell(run.dataset), FramesCell(run),
           run.cornell_objects > 0 ? std::to_string(run.cornell_objects)
                                   : kNoValue,
           s.empty() ? kNoValue : s, FoldCell(run, "cornell_point", s),
           FoldCell(run, "cornell_orientation", s),
           FoldCell(run, "cornell_rectangle", s)});
    }
    return rows;
  };
  const auto used = AppendRows(
      data, p, [](const RunData& r) { return r.Find("cornell_point"); },
      paper_row, our_rows, &t);
  t.notes = {"Paper: Asif et al., ECCV 2014, Table 3 (" + PaperSource(p) +
                 "); mean ± std as printed.",
             "Ours: mean ± std over the folds (as the paper), then the " +
                 ConfidenceText(used) +
                 " bootstrap CI of the mean over images in brackets. Distance "
                 "= point metric, Orientation = point and angle < 30 deg "
                 "(Jiang et al. 2011), Rectangle = IoU > 25% and angle < 30 "
                 "deg; all for the top-ranked grasp."};
  for (const std::string& n : DatasetNotes(used)) t.notes.push_back(n);
  return t;
}

}  // namespace sg::experiments::report

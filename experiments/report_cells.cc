#include "experiments/report_cells.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>
#include <utility>

namespace sg::experiments::report {

std::string FixedNumber(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

std::string ConfidenceText(const std::vector<const RunData*>& runs) {
  std::set<std::string> levels;
  for (const RunData* r : runs) {
    levels.insert(FixedNumber(100.0 * r->confidence, 0) + "%");
  }
  std::string text;
  for (const std::string& l : levels) text += (text.empty() ? "" : "/") + l;
  return text.empty() ? "95%" : text;
}

// One line per distinct dataset of `runs`: size and root; generated data
// is flagged loudly, since its numbers do not compare with the paper's.
std::vector<std::string> DatasetNotes(const std::vector<const RunData*>& runs) {
  std::vector<std::string> notes;
  std::set<std::string> seen;
  for (const RunData* r : runs) {
    const RunDataset& d = r->dataset;
    if (!seen.insert(d.Id() + "\n" + d.root).second) continue;
    std::string line = "Dataset " + d.Id() + ": " +
                       std::to_string(d.frames_selected) + " of " +
                       std::to_string(d.frames_total) + " frames selected";
    // The GT level only matters for OSD-like label ground truth.
    if (!d.level.empty() && (d.kind == "osd" || d.kind == "synthetic")) {
      line += ", GT level " + d.level;
    }
    if (!d.root.empty()) line += ", root " + d.root;
    line += ".";
    if (d.fallback) {
      line += " [generated fallback] GENERATED DATA, not the real dataset (" +
              (d.fallback_reason.empty() ? std::string("real root absent")
                                         : d.fallback_reason) +
              "): these numbers do not compare with the paper's.";
    } else if (d.generated) {
      line += " [generated] synthetic data (datasets/synthetic).";
    }
    notes.push_back(line);
  }
  return notes;
}

// Appends the paper's rows, each followed by our runs of its counterpart
// method, then our remaining runs. Returns the runs used.
std::vector<const RunData*> AppendRows(
    const ResultsData& data, const ReportedTable& paper,
    const std::function<bool(const RunData&)>& has_metric,
    const std::function<std::vector<std::string>(const ReportedRow&)>&
        paper_row,
    const RowFn& our_rows, ReportTable* table) {
  std::vector<const RunData*> used;
  std::set<const RunData*> done;
  auto add_ours = [&](const RunData& run) {
    for (auto& row : our_rows(run)) table->rows.push_back(std::move(row));
    used.push_back(&run);
    done.insert(&run);
  };
  for (const ReportedRow& p : paper.rows) {
    table->rows.push_back(paper_row(p));
    for (const RunData& run : data.runs) {
      if (has_metric(run) && PaperCounterpart(run.method) == p.method) {
        add_ours(run);
      }
    }
  }
  for (const RunData& run : data.runs) {
    if (has_metric(run) && !done.count(&run)) add_ours(run);
  }
  return used;
}

// "paper/reported/<file>": the repository path, not this machine's.
std::string PaperSource(const ReportedTable& t) {
  return "paper/reported/" + std::filesystem::path(t.file).filename().string();
}

std::string PaperValue(const ReportedTable& t, const ReportedRow& row,
                       const std::string& column, int decimals) {
  const double* v = t.Value(row.method, column);
  return v ? FixedNumber(*v, decimals) : kNoValue;
}

std::string Title(const std::string& id) {
  std::string out;
  bool start = true;
  for (char c : id) {
    if (c == '_') {
      out.push_back(' ');
      start = true;
      continue;
    }
    out.push_back(start ? static_cast<char>(std::toupper(c)) : c);
    start = false;
  }
  return out;
}

std::vector<CellAlign> Aligns(std::size_t left, std::size_t total) {
  std::vector<CellAlign> a(total, CellAlign::kRight);
  for (std::size_t i = 0; i < left && i < total; ++i) a[i] = CellAlign::kLeft;
  return a;
}

std::string ObjectsCell(const RunData& run, const std::string& column) {
  const auto it = run.gt_objects.find(column);
  return it == run.gt_objects.end() ? kNoValue : std::to_string(it->second);
}

std::string FormatPercent(double fraction, int decimals) {
  return FixedNumber(100.0 * fraction, decimals);
}

std::string FormatPercentCi(const AggregateRow* row, int decimals) {
  if (row == nullptr) return kNoValue;
  std::string cell = FormatPercent(row->mean, decimals);
  if (row->ci_low && row->ci_high) {
    cell += " [" + FormatPercent(*row->ci_low, decimals) + ", " +
            FormatPercent(*row->ci_high, decimals) + "]";
  }
  return cell;
}

std::string DatasetCell(const RunDataset& dataset) {
  if (dataset.fallback) return dataset.Id() + " [generated fallback]";
  if (dataset.generated) return dataset.Id() + " [generated]";
  return dataset.Id();
}

std::string MethodCell(const RunData& run) {
  std::string cell = run.label.empty() ? run.method : run.label;
  std::string sweep;
  for (const auto& [key, value] : run.sweep) {
    sweep += (sweep.empty() ? "" : ", ") + key + "=" + value;
  }
  return sweep.empty() ? cell : cell + " (" + sweep + ")";
}

std::string FramesCell(const RunData& run) {
  const int ok = run.frames - run.frames_failed;
  std::string cell = std::to_string(ok);
  if (run.frames_failed > 0) {
    cell += " (+" + std::to_string(run.frames_failed) + " failed)";
  }
  return cell;
}

}  // namespace sg::experiments::report

// Test fixtures of the experiment runner: a tiny mOSD-layout dataset
// (learn0.pcd ... 160 x 120 analytic scenes with part labels, categories.csv)
// and helpers to write configs and compare result trees. Small frames keep
// every end-to-end run of the runner well under a second per frame.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "algorithms/core/check.h"
#include "datasets/pcd_io.h"
#include "datasets/synthetic/mosd_labels.h"
#include "datasets/synthetic/test_scenes.h"

namespace sg::testing {

// Writes `count` (<= 4) frames learn0.pcd ... into `dir` (created); with
// `corrupt_last`, one more file learn<count>.pcd that is not a PCD, so
// that reading that frame fails.
inline void WriteMiniOsd(const std::filesystem::path& dir, int count,
                         bool corrupt_last = false) {
  std::filesystem::create_directories(dir);
  synth::TestSceneOptions o;
  o.width = 160;
  o.height = 120;
  o.intrinsics = {131.25f, 131.25f, 79.5f, 59.5f};
  o.camera_distance_m = 0.9;
  std::ofstream csv(dir / "categories.csv");
  csv << "frame,category\n";
  for (int k = 0; k < count; ++k) {
    Frame f;
    switch (k % 4) {
      case 0:
        f = synth::MakeSmallBoxOnBox(o);
        break;
      case 1:
        f = synth::MakeBoxOnCylinder(o);
        break;
      case 2:
        f = synth::MakeTouchingBoxes(o);
        break;
      default:
        f = synth::MakeBoxOnTable(synth::BoxView::kRotated45, o);
    }
    synth::SetMosdPartLabels(&f.ground_truth);
    const std::string name = "learn" + std::to_string(k);
    SG_CHECK(WritePcd((dir / (name + ".pcd")).string(), f,
                      PcdEncoding::kBinaryCompressed,
                      &*f.ground_truth.part_labels)
                 .ok());
    csv << name << "," << (k % 2 ? "stacked boxes" : "boxes") << "\n";
  }
  if (corrupt_last) {
    const std::string name = "learn" + std::to_string(count);
    std::ofstream(dir / (name + ".pcd")) << "this is not a point cloud\n";
    csv << name << ",boxes\n";
  }
}

inline std::string ReadFileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void WriteFileText(const std::filesystem::path& path,
                          const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A CSV without the columns whose name ends in "_ms" (timings, the only
// fields that differ between runs).
inline std::string DropTimingColumns(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::string out;
  std::vector<bool> keep;
  std::size_t start = 0;
  bool header = true;
  while (start < csv.size()) {
    std::size_t end = csv.find('\n', start);
    if (end == std::string::npos) end = csv.size();
    const std::string line = csv.substr(start, end - start);
    start = end + 1;
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        fields.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    fields.push_back(field);
    if (header) {
      for (const std::string& f : fields) {
        keep.push_back(f.size() < 3 || f.substr(f.size() - 3) != "_ms");
      }
      header = false;
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i < keep.size() && keep[i]) out += fields[i] + ",";
    }
    out += "\n";
  }
  return out;
}

// The lines of `text` for which keep(line) is true (line without its '\n'),
// each ended by '\n' (also the last one, when the text lacks it).
template <typename Keep>
std::string KeepLines(const std::string& text, Keep keep) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (keep(line)) out += line + "\n";
  }
  return out;
}

// aggregate.csv / summary.csv rows without those of timing metrics.
inline std::string DropTimingRows(const std::string& csv) {
  return KeepLines(csv, [](const std::string& line) {
    return line.find("time_ms,") == std::string::npos &&
           line.find("cpu_ms,") == std::string::npos;
  });
}

}  // namespace sg::testing

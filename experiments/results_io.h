// The files `surfelgrasp process` writes (DESIGN.md §4), each written
// atomically: into a temporary file beside the target, then renamed, so a
// failed or interrupted run never leaves a half-written file under the
// final name.
//
//   surfels.png, objects.png  16-bit label PNGs aligned with the input
//   grasps.json   {"frame": id, "grasps": [...]}: per grasp object, score,
//                 p_g, q_g, approach_point, approach_dir (metres, camera
//                 frame), width_m, T_camera_gripper (16 numbers, row-major),
//                 pixel_g, pixel_q ([u, v]) and rect_px (4 corners [x, y],
//                 Cornell convention); the overall best first
//   overlay.png   the RGB image with object boundaries, and per grasp its
//                 closing line, rectangle and approach arrow
//   report.json   method, frame, per-stage wall and CPU ms, total_ms,
//                 total_cpu_ms, surfel / object / grasp counts, messages and
//                 the resolved options (option_set.h keys, nested)
//
// JSON numbers are printed with a fixed format (%.6f for metres, scores and
// matrix entries, %.3f for pixels and milliseconds; non-finite -> null), so
// the same result gives byte-identical files.
#pragma once

#include <string>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/results.h"
#include "algorithms/core/status.h"
#include "algorithms/pipeline.h"
#include "experiments/run_options.h"

namespace sg::experiments {

// `s` as a JSON string literal (quotes, backslashes and control characters
// escaped; bytes >= 0x80 passed through, so UTF-8 stays UTF-8).
std::string JsonString(const std::string& s);
// A fixed-format JSON number with `decimals` digits; null when not finite.
std::string JsonNumber(double value, int decimals);

std::string GraspsJson(const std::string& frame_id,
                       const std::vector<Grasp>& grasps);

// What report.json records besides the result itself.
struct RunInfo {
  std::string method;
  std::string input;
  std::string frame_id;
  RunOptions options;
};
std::string ReportJson(const RunInfo& info, const PipelineResult& result);

// Writes `contents` to `path` atomically: to a temporary name beside it
// (".<stem>.tmp<pid><extension>"), then renamed over `path`, so a reader —
// or a run resumed after kill -9 — sees the old file or the whole new one,
// never a part.
Status WriteFileAtomic(const std::string& path, const std::string& contents);
// Whether a file or directory name is such a temporary (also the dataset
// and frame directories that `experiment` and `merge` build under a
// temporary name: ".<name>.tmp<pid>").
bool IsTemporaryName(const std::string& name);
// Removes the temporaries directly inside `dir` (files and directories),
// left there by a killed run; returns how many. A missing `dir` is fine.
int RemoveTemporaries(const std::string& dir);
// The 16-bit label PNG, atomically.
Status WriteLabelPngAtomic(const std::string& path, const LabelImage& labels);
// overlay.png: frame colours, object boundaries (a colour per object; the
// support in grey), grasps (closing line, Cornell rectangle, approach arrow
// from the projected approach point to the grasp centre; the best in red,
// the others in yellow).
Status WriteOverlayPng(const std::string& path, const Frame& frame,
                       const PipelineResult& result);

// All five files of DIR (which must exist).
Status WriteProcessOutputs(const std::string& dir, const Frame& frame,
                           const RunInfo& info, const PipelineResult& result);

}  // namespace sg::experiments

#include "experiments/frame_task.h"

#include <time.h>

#include <chrono>
#include <exception>
#include <filesystem>

#include "experiments/frame_eval.h"
#include "experiments/results_io.h"

namespace sg::experiments {
namespace {

namespace fs = std::filesystem;

double NowMs() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// CPU time of the calling thread: with --jobs > 1 the process CPU time
// would include the frames running beside this one.
double ThreadCpuMs() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

Status WriteFrameFiles(const ExperimentConfig& c, const std::string& dir,
                       const Frame& frame, const PipelineResult& result) {
  const fs::path d(dir);
  const SegmentationResult& seg = result.segmentation;
  if (c.save_labels) {
    if (!seg.surfel_labels.empty()) {
      SG_RETURN_IF_ERROR(
          WriteLabelPngAtomic((d / "surfels.png").string(), seg.surfel_labels));
    }
    const LabelImage objects = seg.object_labels.empty()
                                   ? LabelImage(frame.width, frame.height)
                                   : seg.object_labels;
    SG_RETURN_IF_ERROR(
        WriteLabelPngAtomic((d / "objects.png").string(), objects));
  }
  if (c.save_grasps) {
    SG_RETURN_IF_ERROR(WriteFileAtomic((d / "grasps.json").string(),
                                       GraspsJson(frame.id, result.grasps)));
  }
  if (c.save_overlay) {
    SG_RETURN_IF_ERROR(
        WriteOverlayPng((d / "overlay.png").string(), frame, result));
  }
  return Status::Ok();
}

// Loads and runs; a failure goes into the record. Library exceptions that
// escape a method are caught here so that one frame cannot stop the run.
void LoadAndRun(const ExperimentConfig& c, const ResolvedDataset& d,
                const RunPlan& run, const WorkItem& item, Frame* frame,
                PipelineResult* result, FrameRecord* r) {
  double t0 = NowMs();
  Status s = d.reader->Read(item.frame, frame);
  r->load_ms = NowMs() - t0;
  r->category = frame->ground_truth.category;
  if (!s.ok()) {
    r->ok = false;
    r->error = "load: " + s.ToString();
    return;
  }
  t0 = NowMs();
  const double cpu0 = ThreadCpuMs();
  try {
    s = run.method->Run(*frame, run.options, result);
  } catch (const std::exception& e) {
    s = InternalError(std::string("uncaught exception: ") + e.what());
  }
  r->time_ms = NowMs() - t0;
  r->cpu_ms = ThreadCpuMs() - cpu0;
  if (!s.ok()) {
    r->ok = false;
    r->error = run.method_name + ": " + s.ToString();
    return;
  }
  for (const StageTiming& t : result->timings) {
    r->stages_ms.emplace_back(t.stage, t.ms);
  }
  // normals.estimate_axial_noise: the frame's coefficient (or why none).
  if (result->depth_noise) r->notes.push_back(result->depth_noise->message);
  t0 = NowMs();
  EvaluateFrame(*frame, *result, c, d.spec.level, r);
  r->eval_ms = NowMs() - t0;
}

}  // namespace

Status RunFrameTask(const ExperimentConfig& config, const ExperimentPlan& plan,
                    const WorkItem& item, const std::string& run_dir,
                    FrameRecord* record) {
  const RunPlan& run = plan.runs[item.run];
  const ResolvedDataset& d = plan.datasets[run.dataset];
  FrameRecord r;
  r.frame = d.reader->FrameId(item.frame);
  r.index = item.frame;
  const std::string dir = FrameDir(run_dir, r.frame);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return InternalError(dir + ": cannot create: " + ec.message());
  Frame frame;
  PipelineResult result;
  LoadAndRun(config, d, run, item, &frame, &result, &r);
  if (r.ok) SG_RETURN_IF_ERROR(WriteFrameFiles(config, dir, frame, result));
  // result.json last: its presence marks the frame as finished.
  SG_RETURN_IF_ERROR(
      WriteFileAtomic(FrameRecordPath(run_dir, r.frame), FrameRecordJson(r)));
  *record = std::move(r);
  return Status::Ok();
}

}  // namespace sg::experiments

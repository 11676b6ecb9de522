// The paper's method end to end (Asif, Bennamoun & Sohel, ECCV 2014):
//   Sec. 3.1 surfels   normals -> features -> two-pass labelling ->
//                      fragments -> refinement (annealing | ceres | none)
//   Sec. 3.2 grouping  adjacency graph, convexity, co-planarity -> objects
//   Sec. 3.3 grasping  symmetric pairs, shape descriptor, pose -> grasps
// Frame in, SegmentationResult + grasps out, every stage timed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/results.h"
#include "algorithms/core/status.h"
#include "algorithms/grasping/grasp_options.h"
#include "algorithms/grouping/object_grouping.h"
#include "algorithms/surfels/surfel_options.h"
#include "algorithms/surfels/surfel_refiner.h"

namespace sg {

// All options of the method, one struct per stage. Defaults are each
// stage's defaults (the paper's values where it gives them).
//   normals     -> surfels.normals (organized normal estimation)
//   refinement  -> surfels.refinement (.method: none | annealing | ceres)
// are kept inside SurfelOptions so that there is one source of truth; the
// accessors below name them as stages of their own.
struct MethodOptions {
  SurfelOptions surfels;     // Sec. 3.1 (incl. normals and refinement)
  GroupingOptions grouping;  // Sec. 3.2
  GraspOptions grasping;     // Sec. 3.3
  // false: stop after grouping (no grasps); e.g. for segmentation-only
  // experiments such as Table 2.
  bool run_grasping = true;

  NormalOptions& normals() { return surfels.normals; }
  const NormalOptions& normals() const { return surfels.normals; }
  RefinementOptions& refinement() { return surfels.refinement; }
  const RefinementOptions& refinement() const { return surfels.refinement; }

  // Checks every stage; *why names the stage ("surfels: ...").
  bool IsValid(std::string* why) const;
};

// What one run produces.
struct PipelineResult {
  // surfel_labels, object_labels, surfels, objects; timings of the
  // segmentation stages ("normals", "features", "two_pass", "fragments",
  // "refinement", "surfel_records", "grouping").
  SegmentationResult segmentation;
  // The best grasp of each object, the overall best first (may be empty
  // when no object is graspable; grasp_message says why).
  std::vector<Grasp> grasps;
  // All stages in the order they ran: the segmentation's plus "grasping".
  StageTimings timings;
  std::string grasp_message;
  // The surfel refinement: cost after each iteration / round, termination
  // and diagnostics (e.g. failed surface fits of the Ceres refiner).
  RefinementSummary refinement;
  // The noise-adaptive normal window (normals.target_noise_rad): the axial
  // noise coefficient it used (1/m; 0 when the window is off) and, with
  // normals.estimate_axial_noise, the frame's estimate (ok = false: it fell
  // back to normals.axial_noise_per_m).
  float normals_axial_noise_per_m = 0.0f;
  std::optional<DepthNoiseEstimate> depth_noise;

  double total_ms() const { return TotalMs(timings); }
  double total_cpu_ms() const { return TotalCpuMs(timings); }
  // "<n> surfels, <m> objects, <k> grasps in <t> ms".
  std::string Summary() const;
};

// The paper's method as a Segmenter (surfels + grouping) that also runs its
// grasp selection. Stateless: the same frame and options give the same
// result (annealing uses options.surfels.refinement.seed).
class SurfelGraspPipeline {
 public:
  // Fails with kInvalidArgument on invalid options (before any work), and
  // with each stage's Status otherwise (e.g. an all-invalid frame).
  Status Run(const Frame& frame, const MethodOptions& options,
             PipelineResult* result) const;
};

// For programs that run the method frame after frame (CLI, benchmarks):
// process-wide, keeps freed heap memory for reuse instead of returning it
// to the OS. Each frame allocates and frees tens of MB of per-pixel buffers;
// from 1280x960 on they exceed glibc's dynamic mmap / trim limits, so every
// frame's memory was unmapped and page-faulted in again by the next one
// (~15 000 faults per 1280x960 run). Peak memory is unchanged. A no-op
// outside glibc. Call once, before the first frame.
void KeepFreedMemoryForReuse();

}  // namespace sg

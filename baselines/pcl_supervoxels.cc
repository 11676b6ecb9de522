// The one VCCS adapter shared by vccs, lccp and cpc: PCL types stay here.
#include "baselines/pcl_supervoxels.h"

#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/cpc_segmentation.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include "baselines/label_objects.h"

namespace sg::baselines {
namespace {

using PointT = pcl::PointXYZRGBA;
using SupervoxelMap = std::map<std::uint32_t, pcl::Supervoxel<PointT>::Ptr>;
using Adjacency = std::multimap<std::uint32_t, std::uint32_t>;

// The outcome of one VCCS run: PCL's supervoxels and their adjacency (the
// input of LCCP / CPC) and the supervoxel label of every pixel.
struct SupervoxelRun {
  SupervoxelMap clusters;
  Adjacency adjacency;
  std::vector<std::uint32_t> pixel_labels;  // PCL supervoxel label, 0 = none
};

// The organized frame as a PCL cloud of the same width x height; invalid
// pixels keep NaN coordinates (is_dense = false), so PCL skips them.
pcl::PointCloud<PointT>::Ptr ToPclCloud(const Frame& frame) {
  auto cloud = std::make_shared<pcl::PointCloud<PointT>>(
      static_cast<std::uint32_t>(frame.width),
      static_cast<std::uint32_t>(frame.height));
  cloud->is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < frame.size(); ++i) {
    PointT& p = (*cloud)[i];
    const Eigen::Vector3f& x = frame.points[i];
    const bool valid = frame.IsValid(i) && x.allFinite();
    p.x = valid ? x.x() : nan;
    p.y = valid ? x.y() : nan;
    p.z = valid ? x.z() : nan;
    p.r = frame.colors[i].r;
    p.g = frame.colors[i].g;
    p.b = frame.colors[i].b;
    p.a = 255;
  }
  return cloud;
}

Status RunVccs(const Frame& frame, const VccsOptions& options,
               SupervoxelRun* run) {
  pcl::SupervoxelClustering<PointT> vccs(options.voxel_resolution_m,
                                         options.seed_resolution_m);
  // Always off: PCL would otherwise switch it on for organized clouds and
  // bin the octree in (x/z, y/z, ln z), which is not VCCS as published.
  vccs.setUseSingleCameraTransform(false);
  vccs.setInputCloud(ToPclCloud(frame));
  vccs.setColorImportance(options.color_importance);
  vccs.setSpatialImportance(options.spatial_importance);
  vccs.setNormalImportance(options.use_normals ? options.normal_importance
                                               : 0.0f);
  vccs.extract(run->clusters);
  if (options.refine_iterations > 0)
    vccs.refineSupervoxels(options.refine_iterations, run->clusters);
  if (run->clusters.empty()) {
    return InvalidArgumentError("VCCS found no supervoxel in frame '" +
                                frame.id + "' (too few valid points?)");
  }
  vccs.getSupervoxelAdjacency(run->adjacency);
  const pcl::PointCloud<pcl::PointXYZL>::Ptr labeled = vccs.getLabeledCloud();
  if (labeled->size() != frame.size()) {
    return InternalError("VCCS labelled " + std::to_string(labeled->size()) +
                         " points of frame '" + frame.id + "', expected " +
                         std::to_string(frame.size()));
  }
  run->pixel_labels.resize(labeled->size());
  for (std::size_t i = 0; i < labeled->size(); ++i)
    run->pixel_labels[i] = (*labeled)[i].label;
  return Status::Ok();
}

// Runs `body`, turning a library exception into kInternal.
template <typename Body>
Status Guarded(const std::string& method, const Frame& frame, Body body) {
  try {
    return body();
  } catch (const std::exception& e) {
    return InternalError(method + " on frame '" + frame.id +
                         "': PCL threw: " + e.what());
  } catch (...) {
    return InternalError(method + " on frame '" + frame.id +
                         "': PCL threw a non-standard exception");
  }
}

Status Supervoxels(const std::string& method, const Frame& frame,
                   const VccsOptions& options, SupervoxelRun* run,
                   SegmentationResult* result) {
  std::string why;
  if (!options.IsValid(&why))
    return InvalidArgumentError(method + " options: " + why);
  SG_RETURN_IF_ERROR(CheckBaselineInput(method, frame));
  *result = SegmentationResult{};
  ScopedStageTimer timer(&result->timings, "supervoxels");
  SG_RETURN_IF_ERROR(Guarded(method, frame,
                             [&] { return RunVccs(frame, options, run); }));
  return CompactLabels(run->pixel_labels, frame, &result->surfel_labels);
}

// Object labels from PCL's supervoxel -> segment map, then the hypotheses.
Status WriteSegments(const Frame& frame, const SupervoxelRun& run,
                     const std::map<std::uint32_t, std::uint32_t>& segment_of,
                     SegmentationResult* result) {
  std::vector<std::uint32_t> raw(run.pixel_labels.size(), 0);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const auto it = segment_of.find(run.pixel_labels[i]);
    if (it != segment_of.end()) raw[i] = it->second;
  }
  SG_RETURN_IF_ERROR(CompactLabels(raw, frame, &result->object_labels));
  ObjectsFromLabels(result->object_labels, result->surfel_labels,
                    &result->objects);
  return Status::Ok();
}

// The LCCP criteria, shared by LCCP and CPC (CPCSegmentation derives from
// LCCPSegmentation).
void ConfigureLccp(const LccpOptions& o, pcl::LCCPSegmentation<PointT>* lccp) {
  lccp->setConcavityToleranceThreshold(o.concavity_tolerance_deg);
  lccp->setSmoothnessCheck(o.use_smoothness_check,
                           o.supervoxels.voxel_resolution_m,
                           o.supervoxels.seed_resolution_m,
                           o.smoothness_threshold);
  lccp->setSanityCheck(o.use_sanity_criterion);
  lccp->setKFactor(static_cast<std::uint32_t>(o.k_factor));
  // PCL's own merge of small segments is off: it visits the supervoxels in
  // the order of its boost::adjacency_list<setS, setS> vertex set, i.e. of
  // their heap addresses, and its outcome depends on that order (29-31
  // segments on the real frame_2012... depending only on earlier
  // allocations, e.g. the length of --out). MergeSmallSegments repeats it
  // in supervoxel-label order (the order PCL adds the vertices in).
  lccp->setMinSegmentSize(0);
}

using SegmentSets = std::map<std::uint32_t, std::set<std::uint32_t>>;

// Segment labels renumbered 1, 2, ... in the order of each segment's first
// supervoxel label (PCL's doGrouping numbering when its vertex order is the
// label order), so the labels do not depend on PCL's vertex order either.
void CanonicalSegmentLabels(std::map<std::uint32_t, std::uint32_t>* sv_to_seg) {
  std::map<std::uint32_t, std::uint32_t> renumbered;
  for (auto& [sv, seg] : *sv_to_seg) {
    const auto it = renumbered.try_emplace(seg, renumbered.size() + 1).first;
    seg = it->second;
  }
}

// PCL's computeSegmentAdjacency over `neighbours` (supervoxel adjacency).
SegmentSets SegmentNeighbours(std::map<std::uint32_t, std::uint32_t>& sv_to_seg,
                              const SegmentSets& neighbours) {
  SegmentSets out;
  for (const auto& [sv, adjacent] : neighbours) {
    const std::uint32_t seg = sv_to_seg[sv];
    for (std::uint32_t n : adjacent) {
      const std::uint32_t other = sv_to_seg[n];
      if (other != seg) out[seg].insert(other);
    }
  }
  return out;
}

// PCL 1.13's LCCPSegmentation::mergeSmallSegments, statement for statement
// (its quirks included: a segment's supervoxels are moved one visit at a
// time), with the supervoxels visited in label order. `neighbours`: every
// supervoxel of the clusters, with its adjacent supervoxels.
void MergeSmallSegments(std::uint32_t min_size, const SegmentSets& neighbours,
                        std::map<std::uint32_t, std::uint32_t>* sv_to_seg) {
  if (min_size == 0) return;
  std::map<std::uint32_t, std::uint32_t>& seg_of = *sv_to_seg;
  SegmentSets members;
  for (const auto& [sv, seg] : seg_of) members[seg].insert(sv);
  SegmentSets adjacent = SegmentNeighbours(seg_of, neighbours);
  std::set<std::uint32_t> filtered;
  bool again = true;
  while (again) {
    again = false;
    for (const auto& [sv, unused] : neighbours) {
      const std::uint32_t current = seg_of[sv];
      std::uint32_t largest = current;
      std::size_t largest_size = members[current].size();
      if (adjacent[current].empty()) continue;
      if (members[current].size() > min_size) continue;
      again = true;
      for (std::uint32_t n : adjacent[current]) {
        if (members[n].size() >= largest_size) {
          largest = n;
          largest_size = members[n].size();
        }
      }
      if (largest == current || filtered.count(largest) > 0) continue;
      seg_of[sv] = largest;
      filtered.insert(current);
      for (std::uint32_t m : members[current]) members[largest].insert(m);
    }
    for (std::uint32_t f : filtered) members.erase(f);
    adjacent = SegmentNeighbours(seg_of, neighbours);
  }
}

// The supervoxel adjacency as sets, one entry per supervoxel of `run`.
SegmentSets SupervoxelNeighbours(const SupervoxelRun& run) {
  SegmentSets out;
  for (const auto& [sv, unused] : run.clusters) out[sv];
  for (const auto& [a, b] : run.adjacency) {
    if (a == b || !run.clusters.count(a) || !run.clusters.count(b)) continue;
    out[a].insert(b);
    out[b].insert(a);
  }
  return out;
}

// PCL's segment map made independent of its vertex order: canonical
// labels, then the small segments merged (min_segment_size).
void FinishSegments(const SupervoxelRun& run, const LccpOptions& o,
                    std::map<std::uint32_t, std::uint32_t>* sv_to_seg) {
  CanonicalSegmentLabels(sv_to_seg);
  MergeSmallSegments(static_cast<std::uint32_t>(o.min_segment_size),
                     SupervoxelNeighbours(run), sv_to_seg);
}

}  // namespace

Status VccsSegmenter::Segment(const Frame& frame, SegmentationResult* result) {
  SupervoxelRun run;
  SG_RETURN_IF_ERROR(Supervoxels(name(), frame, options_, &run, result));
  result->message = "vccs: " + std::to_string(run.clusters.size()) +
                    " supervoxels";
  return Status::Ok();
}

Status LccpSegmenter::Segment(const Frame& frame, SegmentationResult* result) {
  std::string why;
  if (!options_.IsValid(&why))
    return InvalidArgumentError("lccp options: " + why);
  SupervoxelRun run;
  SG_RETURN_IF_ERROR(
      Supervoxels(name(), frame, options_.supervoxels, &run, result));
  ScopedStageTimer timer(&result->timings, "lccp");
  std::map<std::uint32_t, std::uint32_t> segment_of;
  SG_RETURN_IF_ERROR(Guarded(name(), frame, [&] {
    pcl::LCCPSegmentation<PointT> lccp;
    ConfigureLccp(options_, &lccp);
    lccp.setInputSupervoxels(run.clusters, run.adjacency);
    lccp.segment();
    lccp.getSupervoxelToSegmentMap(segment_of);
    FinishSegments(run, options_, &segment_of);
    return Status::Ok();
  }));
  SG_RETURN_IF_ERROR(WriteSegments(frame, run, segment_of, result));
  result->message = "lccp: " + std::to_string(result->objects.size()) +
                    " segments of " + std::to_string(run.clusters.size()) +
                    " supervoxels";
  return Status::Ok();
}

Status CpcSegmenter::Segment(const Frame& frame, SegmentationResult* result) {
  std::string why;
  if (!options_.IsValid(&why))
    return InvalidArgumentError("cpc options: " + why);
  SupervoxelRun run;
  SG_RETURN_IF_ERROR(
      Supervoxels(name(), frame, options_.lccp.supervoxels, &run, result));
  ScopedStageTimer timer(&result->timings, "cpc");
  std::map<std::uint32_t, std::uint32_t> segment_of;
  SG_RETURN_IF_ERROR(Guarded(name(), frame, [&] {
    pcl::CPCSegmentation<PointT> cpc;
    ConfigureLccp(options_.lccp, &cpc);
    cpc.setCutting(static_cast<std::uint32_t>(options_.max_cuts),
                   static_cast<std::uint32_t>(options_.cutting_min_segments),
                   options_.min_cut_score, options_.locally_constrained,
                   options_.directed_cutting, options_.clean_cutting);
    cpc.setRANSACIterations(
        static_cast<std::uint32_t>(options_.ransac_iterations));
    cpc.setInputSupervoxels(run.clusters, run.adjacency);
    cpc.segment();
    cpc.getSupervoxelToSegmentMap(segment_of);
    FinishSegments(run, options_.lccp, &segment_of);
    return Status::Ok();
  }));
  SG_RETURN_IF_ERROR(WriteSegments(frame, run, segment_of, result));
  result->message = "cpc: " + std::to_string(result->objects.size()) +
                    " segments of " + std::to_string(run.clusters.size()) +
                    " supervoxels";
  return Status::Ok();
}

}  // namespace sg::baselines

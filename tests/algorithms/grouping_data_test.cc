// Grouping (Sec. 3.2) on the real surfels of osd-learn: every frame is
// segmented into surfels once (the expensive part), then grouping variants
// run on the same surfels and are scored with the OSD precision / recall
// (object and part level, per category). The numbers are printed for the
// notes; the default configuration is guarded by floors a little below the
// values measured when written (paper/method_notes.md, "Sec. 3.2
// Grouping"). Skips when ../shared/data is absent.
//
// Diagnostics (not asserted): SG_GROUPING_VERBOSE=<substring of frame ids>
// (or of their category, or "all") prints, for each such frame, every adjacency
// edge and co-planar merge that joins surfels of different ground-truth objects
// (false merges) or cuts surfels of one object (false cuts), with the
// convexity lines' result. SG_GROUPING_SURFELS=normal_split[:valley] segments
// with the normal-mode split (surfels.normal_split.enabled; the Table 2
// variant) instead of the default surfels ("normal_split+wide": with the
// wide-crease bound too); the floors then do not apply.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/grouping/object_grouping.h"
#include "algorithms/grouping/surfel_stats.h"
#include "algorithms/surfels/surfel_segmenter.h"
#include "datasets/image_io.h"
#include "datasets/osd.h"
#include "datasets/ply_io.h"
#include "eval/object_precision_recall.h"
#include "tests/support/test_data.h"

namespace sg {
namespace {

// Floors for the default GroupingOptions on the default surfels (measured
// when written minus ~1 point; see method_notes).
// Measured: object 96.13 % / 89.97 %, part recall 96.15 %, stacked boxes
// precision 89.46 %.
constexpr double kFloorObjectPrecision = 0.95;
constexpr double kFloorObjectRecall = 0.885;
constexpr double kFloorPartRecall = 0.95;
constexpr double kFloorStackedPrecision = 0.88;

struct Segmented {
  Frame frame;
  SegmentationResult seg;  // surfels only
};

bool NormalSplitSurfels() {
  const char* v = std::getenv("SG_GROUPING_SURFELS");
  return v != nullptr && std::string(v).starts_with("normal_split");
}

// "normal_split:F" also sets normal_split.max_valley_fraction = F.
float NormalSplitValley(float fallback) {
  const char* v = std::getenv("SG_GROUPING_SURFELS");
  const std::string s = v == nullptr ? "" : v;
  const std::size_t colon = s.find(':');
  return colon == std::string::npos ? fallback : std::stof(s.substr(colon + 1));
}

// "normal_split+wide" (after the valley, if any) also sets
// normal_split.wide_crease.
bool WideCreaseSurfels() {
  const char* v = std::getenv("SG_GROUPING_SURFELS");
  return NormalSplitSurfels() &&
         std::string(v).find("+wide") != std::string::npos;
}

const std::vector<Segmented>& OsdSurfels(const std::string& dir) {
  static std::vector<Segmented>* samples = [&dir] {
    auto* out = new std::vector<Segmented>();
    std::unique_ptr<DatasetReader> reader;
    if (!OpenOsdDataset(dir, {}, &reader).ok()) return out;
    for (std::size_t i = 0; i < reader->size(); ++i) {
      Segmented s;
      if (!reader->Read(i, &s.frame).ok()) continue;
      SurfelOptions options;
      options.normal_split.enabled = NormalSplitSurfels();
      options.normal_split.max_valley_fraction =
          NormalSplitValley(options.normal_split.max_valley_fraction);
      options.normal_split.wide_crease = WideCreaseSurfels();
      SurfelSegmenter segmenter(options);
      if (!segmenter.Segment(s.frame, &s.seg).ok()) continue;
      out->push_back(std::move(s));
    }
    return out;
  }();
  return *samples;
}

// Majority ground-truth object label of each surfel (index by surfel id).
std::vector<Label> MajorityObject(const Segmented& s) {
  const LabelImage& gt = *s.frame.ground_truth.object_labels;
  std::vector<Label> out(s.seg.surfel_labels.MaxLabel() + 1, kUnlabeled);
  for (const Surfel& surfel : s.seg.surfels) {
    std::map<Label, int> votes;
    for (std::uint32_t i : surfel.pixels) ++votes[gt.data()[i]];
    int best = 0;
    for (const auto& [label, n] : votes) {
      if (label != kUnlabeled && n > best) {
        best = n;
        out[surfel.id] = label;
      }
    }
  }
  return out;
}

bool Verbose(const Frame& frame) {
  const char* v = std::getenv("SG_GROUPING_VERBOSE");
  if (v == nullptr) return false;
  return std::string(v) == "all" || frame.id.find(v) != std::string::npos ||
         frame.ground_truth.category.find(v) != std::string::npos;
}

// With SG_GROUPING_PNG_DIR set: <id>_surfels.png / <id>_objects.png, the
// labels in colour blended with the image, ground-truth object borders
// white.
void MaybeWritePngs(const Segmented& s, const SegmentationResult& grouped) {
  const char* dir = std::getenv("SG_GROUPING_PNG_DIR");
  if (dir == nullptr) return;
  const LabelImage& gt = *s.frame.ground_truth.object_labels;
  for (auto [name, labels] : {std::pair{"surfels", &grouped.surfel_labels},
                              std::pair{"objects", &grouped.object_labels}}) {
    Frame f = s.frame;
    for (int v = 0; v < f.height; ++v) {
      for (int u = 0; u < f.width; ++u) {
        const std::size_t i = gt.Index(u, v);
        Rgb8& c = f.colors[i];
        const Rgb8 l = LabelColor(labels->data()[i]);
        c = Rgb8{static_cast<std::uint8_t>((c.r + 3 * l.r) / 4),
                 static_cast<std::uint8_t>((c.g + 3 * l.g) / 4),
                 static_cast<std::uint8_t>((c.b + 3 * l.b) / 4)};
        if (u + 1 < f.width && gt.data()[i] != gt.data()[i + 1]) {
          c = Rgb8{255, 255, 255};
        }
        if (v + 1 < f.height && gt.data()[i] != gt.data()[i + f.width]) {
          c = Rgb8{255, 255, 255};
        }
      }
    }
    EXPECT_TRUE(
        WriteRgbPng(std::string(dir) + "/" + f.id + "_" + name + ".png", f)
            .ok());
  }
}

// Prints the edges whose decision disagrees with the ground truth.
void DumpDecisions(const Segmented& s, const GroupingOptions& options) {
  std::vector<SurfelGeometry> geometry;
  ASSERT_TRUE(GatherSurfelGeometry(s.frame, s.seg.surfel_labels, s.seg.surfels,
                                   options.max_points_per_surfel, &geometry)
                  .ok());
  std::vector<int> index_of(s.seg.surfel_labels.MaxLabel() + 1, -1);
  for (std::size_t k = 0; k < geometry.size(); ++k)
    index_of[geometry[k].id] = static_cast<int>(k);
  AdjacencyGraph graph;
  ASSERT_TRUE(BuildAdjacencyGraph(s.frame, s.seg.surfel_labels,
                                  options.adjacency, &graph)
                  .ok());
  const std::vector<Label> gt = MajorityObject(s);
  // Surfels that straddle two ground-truth objects: no grouping can undo.
  const LabelImage& gt_image = *s.frame.ground_truth.object_labels;
  for (const Surfel& surfel : s.seg.surfels) {
    std::map<Label, int> votes;
    for (std::uint32_t i : surfel.pixels) ++votes[gt_image.data()[i]];
    for (const auto& [label, n] : votes) {
      if (label != gt[surfel.id] && label != kUnlabeled && n >= 150) {
        std::printf("  IMPURE surfel %d (gt %d, %zu px): %d px of gt %d\n",
                    surfel.id, gt[surfel.id], surfel.pixels.size(), n, label);
      }
    }
  }
  for (const AdjacencyEdge& e : graph.edges) {
    const SurfelGeometry& a = geometry[index_of[e.a]];
    const SurfelGeometry& b = geometry[index_of[e.b]];
    if (a.valid_point_count < options.min_surfel_points ||
        b.valid_point_count < options.min_surfel_points)
      continue;
    std::vector<Eigen::Vector3f> contacts;
    for (std::uint32_t i : e.contact_pixels)
      contacts.push_back(s.frame.points[i]);
    const ConvexityResult c = TestConvexity(a, b, contacts, options.convexity);
    const bool merged = c.relation == ShapeRelation::kConvex ||
                        c.relation == ShapeRelation::kFlat;
    const bool same = gt[e.a] == gt[e.b];
    if (merged == same) continue;
    std::printf(
        "  %s edge %d(gt %d, %zu pts) - %d(gt %d, %zu pts): %s, %d lines, "
        "max d_p %.1f mm, %zu contacts, normals %.0f deg\n",
        merged ? "FALSE MERGE" : "false cut", e.a, gt[e.a], a.valid_point_count,
        e.b, gt[e.b], b.valid_point_count, ShapeRelationName(c.relation),
        c.lines_tested, 1e3f * c.max_dp_m, e.contact_pixels.size(),
        std::acos(std::clamp(a.mean_normal.dot(b.mean_normal), -1.0f, 1.0f)) *
            57.2958f);
  }
  for (std::size_t x = 0; x < geometry.size(); ++x) {
    for (std::size_t y = x + 1; y < geometry.size(); ++y) {
      const SurfelGeometry& a = geometry[x];
      const SurfelGeometry& b = geometry[y];
      if (gt[a.id] == gt[b.id] || graph.Adjacent(a.id, b.id)) continue;
      if (a.valid_point_count < options.min_surfel_points ||
          b.valid_point_count < options.min_surfel_points)
        continue;
      const CoplanarityResult c = TestCoplanarity(a, b, options.coplanarity);
      if (!c.coplanar) continue;
      std::printf(
          "  co-planar pair %d(gt %d, %zu pts) - %d(gt %d, %zu pts): "
          "angle %.1f deg, intersection %.2f, rms +%.1f mm (merged only when "
          "neither has a convex relation)\n",
          a.id, gt[a.id], a.valid_point_count, b.id, gt[b.id],
          b.valid_point_count, c.normal_angle_rad * 57.2958f, c.intersection,
          1e3f * c.rms_increase_m);
    }
  }
}

// SG_GROUPING_CAUSES=1 (diagnostic, not asserted): every ground-truth
// object pixel outside the object's best hypothesis is charged to a cause:
// unlabelled (surfel label 0), impure (in a surfel whose majority is another
// object), not adjacent (in a surfel of the object that no chain of
// adjacency edges between the object's own surfels links to a surfel of the
// best hypothesis) or cut (linked, but not merged). Prints one line per
// object that loses >= 2 % and the totals in recall points.
struct CauseTotals {
  double unlabelled = 0, impure = 0, not_adjacent = 0, cut = 0;
  int objects = 0;
};

bool CausesWanted() { return std::getenv("SG_GROUPING_CAUSES") != nullptr; }

void AccountCauses(const Segmented& s, const SegmentationResult& grouped,
                   const eval::ObjectPrecisionRecallResult& pr,
                   const GroupingOptions& options, CauseTotals* totals) {
  const LabelImage& gt = *s.frame.ground_truth.object_labels;
  const std::vector<Label> major = MajorityObject(s);
  AdjacencyGraph graph;
  ASSERT_TRUE(BuildAdjacencyGraph(s.frame, grouped.surfel_labels,
                                  options.adjacency, &graph)
                  .ok());
  const std::size_t n = grouped.surfel_labels.MaxLabel() + 1;
  std::vector<Label> object_of(n, kUnlabeled);
  for (std::size_t i = 0; i < gt.data().size(); ++i) {
    const Label l = grouped.surfel_labels.data()[i];
    if (l != kUnlabeled) object_of[l] = grouped.object_labels.data()[i];
  }
  for (const eval::ObjectMatch& m : pr.objects) {
    // Surfels of this object linked to the best hypothesis through edges
    // between the object's own surfels.
    std::vector<char> linked(n, 0);
    std::vector<Label> stack;
    for (std::size_t l = 1; l < n; ++l) {
      if (major[l] == m.gt_label && object_of[l] == m.segment &&
          m.segment != kUnlabeled) {
        linked[l] = 1;
        stack.push_back(static_cast<Label>(l));
      }
    }
    while (!stack.empty()) {
      const Label l = stack.back();
      stack.pop_back();
      for (const AdjacencyEdge& e : graph.edges) {
        const Label o = e.a == l ? e.b : (e.b == l ? e.a : kUnlabeled);
        if (o == kUnlabeled || linked[o] || major[o] != m.gt_label) continue;
        linked[o] = 1;
        stack.push_back(o);
      }
    }
    double unl = 0, imp = 0, nadj = 0, cut = 0;
    std::map<Label, int> lost_in;
    for (std::size_t i = 0; i < gt.data().size(); ++i) {
      if (gt.data()[i] != m.gt_label) continue;
      if (m.segment != kUnlabeled &&
          grouped.object_labels.data()[i] == m.segment)
        continue;
      const Label l = grouped.surfel_labels.data()[i];
      if (l == kUnlabeled) {
        ++unl;
      } else if (major[l] != m.gt_label) {
        ++imp;
        ++lost_in[l];
      } else if (!linked[l]) {
        ++nadj;
        ++lost_in[l];
      } else {
        ++cut;
        ++lost_in[l];
      }
    }
    const double g = static_cast<double>(m.gt_pixels);
    if (m.precision < 0.97) {
      std::printf("causes | %s gt %d precision %.3f (segment %d, %zu px)\n",
                  s.frame.id.c_str(), m.gt_label, m.precision, m.segment,
                  m.segment_pixels);
    }
    totals->unlabelled += unl / g;
    totals->impure += imp / g;
    totals->not_adjacent += nadj / g;
    totals->cut += cut / g;
    ++totals->objects;
    if ((unl + imp + nadj + cut) / g < 0.02) continue;
    std::printf(
        "causes | %s gt %d (%zu px) recall %.3f: unlabelled %.0f impure %.0f "
        "not-adjacent %.0f cut %.0f | lost in surfels:",
        s.frame.id.c_str(), m.gt_label, m.gt_pixels, m.recall, unl, imp, nadj,
        cut);
    for (const auto& [l, c] : lost_in)
      std::printf(" %d(%s%s,%d px)", l, major[l] == m.gt_label ? "" : "gt ",
                  major[l] == m.gt_label ? (linked[l] ? "cut" : "nadj")
                                         : std::to_string(major[l]).c_str(),
                  c);
    std::printf("\n");
  }
}

struct Scores {
  eval::PrecisionRecallSummary part, object;
  double mean_grouping_cpu_ms = 0.0;  // over frames (noisy: not asserted)
  std::vector<eval::PrecisionRecallSummary> part_cats, object_cats;
  double Category(const std::string& name, bool precision) const {
    for (const auto& c : object_cats) {
      if (c.category == name)
        return precision ? c.mean_precision : c.mean_recall;
    }
    return 0.0;
  }
};

Scores Evaluate(const std::vector<Segmented>& samples,
                const GroupingOptions& options, bool dump) {
  std::vector<eval::ObjectPrecisionRecallResult> part, object;
  CauseTotals causes;
  double sum_cpu_ms = 0.0;
  for (const Segmented& s : samples) {
    SegmentationResult seg = s.seg;
    const Status st = GroupSurfels(s.frame, options, &seg);
    EXPECT_TRUE(st.ok()) << s.frame.id << ": " << st.ToString();
    if (!st.ok()) continue;
    sum_cpu_ms += seg.timings.back().cpu_ms;
    for (auto [level, out] : {std::pair{eval::GtLevel::kPart, &part},
                              std::pair{eval::GtLevel::kObject, &object}}) {
      eval::ObjectPrecisionRecallResult pr;
      EXPECT_TRUE(eval::ComputeObjectPrecisionRecall(
                      s.frame.ground_truth, level, seg.object_labels, &pr)
                      .ok());
      out->push_back(pr);
    }
    if (dump && CausesWanted())
      AccountCauses(s, seg, object.back(), options, &causes);
    if (dump && Verbose(s.frame)) {
      const auto& pr = object.back();
      std::printf("%s (%s): object precision %.3f recall %.3f; %s\n",
                  s.frame.id.c_str(), pr.category.c_str(), pr.mean_precision,
                  pr.mean_recall, seg.message.c_str());
      for (const eval::ObjectMatch& m : pr.objects) {
        std::printf("  gt %d -> segment %d: precision %.3f recall %.3f\n",
                    m.gt_label, m.segment, m.precision, m.recall);
      }
      DumpDecisions(s, options);
      MaybeWritePngs(s, seg);
    }
  }
  if (causes.objects > 0) {
    const double k = 100.0 / causes.objects;
    std::printf(
        "causes | total over %d objects, recall points: unlabelled %.2f "
        "impure %.2f not-adjacent %.2f cut %.2f\n",
        causes.objects, k * causes.unlabelled, k * causes.impure,
        k * causes.not_adjacent, k * causes.cut);
  }
  Scores r;
  r.mean_grouping_cpu_ms = sum_cpu_ms / std::max<std::size_t>(1, object.size());
  EXPECT_TRUE(
      eval::SummarizeObjectPrecisionRecall(part, &r.part, &r.part_cats).ok());
  EXPECT_TRUE(
      eval::SummarizeObjectPrecisionRecall(object, &r.object, &r.object_cats)
          .ok());
  return r;
}

void Print(const char* name, const Scores& r) {
  std::printf(
      "grouping-eval | %-40s | object %5.2f / %5.2f | part %5.2f / "
      "%5.2f |",
      name, 100 * r.object.mean_precision, 100 * r.object.mean_recall,
      100 * r.part.mean_precision, 100 * r.part.mean_recall);
  for (const auto& c : r.object_cats) {
    std::printf(" %s %5.2f / %5.2f |", c.category.c_str(),
                100 * c.mean_precision, 100 * c.mean_recall);
  }
  std::printf(" grouping cpu %.2f ms per frame |\n", r.mean_grouping_cpu_ms);
}

struct Variant {
  const char* name;
  GroupingOptions options;
};

std::vector<Variant> Variants() {
  std::vector<Variant> v;
  v.push_back({"default", GroupingOptions()});
  GroupingOptions o;
  o.coplanarity.max_centroid_distance_m = 0.0f;
  v.push_back({"co-planarity without centroid check", o});
  o = GroupingOptions();
  o.coplanarity.max_centroid_distance_m = 0.02f;
  v.push_back({"centroid check 2 cm", o});
  o = GroupingOptions();
  o.convexity.require_all_lines = false;
  v.push_back({"convexity: any number of lines", o});
  o.coplanarity.max_centroid_distance_m = 0.0f;
  v.push_back({"session 1 (any lines, no centroid check)", o});
  o = GroupingOptions();
  o.use_coplanarity = false;
  v.push_back({"no co-planarity pass", o});
  o = GroupingOptions();
  o.coplanarity.occluded_parts = true;
  v.push_back({"co-planarity also for occluded parts", o});
  o = GroupingOptions();
  o.convexity.crease_sections = false;
  v.push_back({"sections along the contacts' axis (session 3)", o});
  // Table 2's surfelgrasp-variant grouping (with SG_GROUPING_SURFELS=
  // normal_split+wide these are its surfels too), the container rims and
  // their sensitivity: diagnostics, run only when SG_GROUPING_SURFELS or
  // SG_GROUPING_ONLY is set (CI time).
  const char* only = std::getenv("SG_GROUPING_ONLY");
  if (only == nullptr && std::getenv("SG_GROUPING_SURFELS") == nullptr) {
    return v;
  }
  o = GroupingOptions();
  o.coplanarity.occluded_parts = true;
  o.convexity.tangent_planes = true;
  v.push_back({"variant: occluded parts + tangent planes", o});
  o.container.enabled = true;
  v.push_back({"variant + container rims", o});
  // Sensitivity of the container rule (parameters chosen on osd-learn).
  GroupingOptions x = o;
  x.container.min_arc_angle_rad = 0.6981317f;
  v.push_back({"variant + rims, arc 40 deg", x});
  x = o;
  x.container.max_rim_rms_m = 0.006f;
  v.push_back({"variant + rims, rim rms 6 mm", x});
  x = o;
  x.container.min_wall_angle_rad = 0.7853982f;
  v.push_back({"variant + rims, wall 45 deg", x});
  x = o;
  x.container.min_inside_fraction = 0.8f;
  v.push_back({"variant + rims, inside 0.8", x});
  // SG_GROUPING_ONLY=<substring>: only the variants whose name has it.
  if (only != nullptr) {
    std::erase_if(v, [only](const Variant& x) {
      return std::string(x.name).find(only) == std::string::npos;
    });
  }
  return v;
}

TEST(GroupingDataTest, OsdLearnVariants) {
  SG_REQUIRE_SHARED_DATA(data);
  const std::vector<Segmented>& samples =
      OsdSurfels((data / "osd-learn").string());
  ASSERT_EQ(samples.size(), 45u) << "every frame loads and segments";
  Scores defaults;
  for (const Variant& v : Variants()) {
    const Scores r = Evaluate(samples, v.options,
                              std::string(v.name) == "default" ||
                                  std::string(v.name).starts_with("variant"));
    Print(v.name, r);
    if (std::string(v.name) == "default") defaults = r;
  }
  if (NormalSplitSurfels())
    GTEST_SKIP() << "floors are for the default surfels";
  EXPECT_GE(defaults.object.mean_precision, kFloorObjectPrecision);
  EXPECT_GE(defaults.object.mean_recall, kFloorObjectRecall);
  EXPECT_GE(defaults.part.mean_recall, kFloorPartRecall);
  EXPECT_GE(defaults.Category("stacked boxes", true), kFloorStackedPrecision);
}

}  // namespace
}  // namespace sg

#include "algorithms/grouping/object_grouping.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <vector>

#include "algorithms/core/timing.h"
#include "algorithms/grouping/occlusion_gap.h"
#include "algorithms/grouping/surfel_stats.h"

namespace sg {

bool GroupingOptions::IsValid(std::string* why) const {
  return adjacency.IsValid(why) && convexity.IsValid(why) &&
         coplanarity.IsValid(why) && support.IsValid(why) &&
         container.IsValid(why);
}

namespace {

// Union-find over surfel indices; the smaller root wins, so the partition
// and its representatives do not depend on the order of the unions.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int Find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void Union(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return;
    if (a > b) std::swap(a, b);
    parent_[b] = a;
  }

 private:
  std::vector<int> parent_;
};

struct GroupingState {
  std::vector<SurfelGeometry> geometry;
  std::vector<int> index_of;  // surfel id -> index into geometry
  AdjacencyGraph graph;
  std::vector<bool> small, has_convex;
  int convex = 0, flat = 0, concave = 0, coplanar = 0, attached = 0;
  int container = 0;
};

// Whether some pixel has a valid point (CountValid() > 0, stopping at the
// first one instead of counting the frame).
bool AnyValidPoint(const Frame& frame) {
  return std::any_of(frame.points.begin(), frame.points.end(),
                     Frame::IsValidPoint);
}

Status CheckInput(const Frame& frame, const SegmentationResult& r) {
  if (!frame.IsConsistent()) {
    return InvalidArgumentError("grouping: frame '" + frame.id +
                                "' is inconsistent (sizes disagree)");
  }
  if (!AnyValidPoint(frame)) {
    return FailedPreconditionError("grouping: frame '" + frame.id +
                                   "' has no valid point");
  }
  if (r.surfel_labels.width() != frame.width ||
      r.surfel_labels.height() != frame.height) {
    return InvalidArgumentError("grouping: surfel label image of frame '" +
                                frame.id + "' does not match its size");
  }
  if (r.surfels.empty()) {
    return FailedPreconditionError("grouping: frame '" + frame.id +
                                   "' has no surfels to group");
  }
  return Status::Ok();
}

void ConvexityPass(const Frame& frame, const GroupingOptions& options,
                   GroupingState* st, UnionFind* uf) {
  std::vector<Eigen::Vector3f> contacts;
  for (const AdjacencyEdge& e : st->graph.edges) {
    const int a = st->index_of[e.a], b = st->index_of[e.b];
    if (st->small[a] || st->small[b]) continue;
    contacts.clear();
    for (std::uint32_t i : e.contact_pixels)
      contacts.push_back(frame.points[i]);
    const ConvexityResult c = TestConvexity(st->geometry[a], st->geometry[b],
                                            contacts, options.convexity);
    switch (c.relation) {
      case ShapeRelation::kConvex:
        ++st->convex;
        st->has_convex[a] = st->has_convex[b] = true;
        uf->Union(a, b);
        break;
      case ShapeRelation::kFlat:
        ++st->flat;
        uf->Union(a, b);
        break;
      case ShapeRelation::kConcave:
      case ShapeRelation::kUndetermined:
        ++st->concave;
        break;
    }
  }
}

// The paper's candidates: no convex relation. With occluded_parts, a pair
// with one is tested too, but merged only when an occluder covers the image
// gap between the two (occlusion_gap.h); the groups are those after the
// convexity pass, so a part's other faces do not count as a gap.
void CoplanarityPass(const Frame& frame, const LabelImage& labels,
                     const GroupingOptions& options, GroupingState* st,
                     UnionFind* uf) {
  const CoplanarityOptions& o = options.coplanarity;
  std::vector<int> eligible;
  for (std::size_t k = 0; k < st->geometry.size(); ++k) {
    if (!st->small[k] && (o.occluded_parts || !st->has_convex[k]) &&
        st->geometry[k].has_plane) {
      eligible.push_back(static_cast<int>(k));
    }
  }
  std::vector<std::vector<std::uint32_t>> boundaries;
  std::vector<int> group_of;
  if (o.occluded_parts) {
    boundaries = LabelBoundaries(labels);
    group_of.assign(st->index_of.size(), -1);
    for (std::size_t l = 1; l < st->index_of.size(); ++l) {
      if (st->index_of[l] >= 0) group_of[l] = uf->Find(st->index_of[l]);
    }
  }
  for (std::size_t x = 0; x < eligible.size(); ++x) {
    for (std::size_t y = x + 1; y < eligible.size(); ++y) {
      const SurfelGeometry& a = st->geometry[eligible[x]];
      const SurfelGeometry& b = st->geometry[eligible[y]];
      if (st->graph.Adjacent(a.id, b.id)) continue;
      if (uf->Find(eligible[x]) == uf->Find(eligible[y])) continue;
      const CoplanarityResult c = TestCoplanarity(a, b, o);
      if (!c.coplanar) continue;
      const bool paper = !st->has_convex[eligible[x]] &&
                         !st->has_convex[eligible[y]];
      if (!paper &&
          !GapIsOccluded(frame, labels, group_of, a.id, b.id,
                         boundaries[a.id], boundaries[b.id], c.combined,
                         o.occluder_margin_m)) {
        continue;
      }
      ++st->coplanar;
      uf->Union(eligible[x], eligible[y]);
    }
  }
}

// Each small surfel joins the tested neighbour it shares most boundary
// pixels with (ties: the lower id, as edges are sorted).
void AttachSmallSurfels(GroupingState* st, UnionFind* uf) {
  const std::size_t n = st->geometry.size();
  std::vector<std::size_t> best_contacts(n, 0);
  std::vector<int> best(n, -1);
  auto consider = [&](int small, int other, std::size_t contacts) {
    if (!st->small[small] || st->small[other]) return;
    if (contacts > best_contacts[small]) {
      best_contacts[small] = contacts;
      best[small] = other;
    }
  };
  for (const AdjacencyEdge& e : st->graph.edges) {
    const int a = st->index_of[e.a], b = st->index_of[e.b];
    consider(a, b, e.contact_pixels.size());
    consider(b, a, e.contact_pixels.size());
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (best[k] < 0) continue;
    uf->Union(static_cast<int>(k), best[k]);
    ++st->attached;
  }
}

// Hypotheses numbered in raster order of their first pixel.
void BuildHypotheses(const GroupingState& st, UnionFind* uf,
                     SegmentationResult* r) {
  const LabelImage& surfels = r->surfel_labels;
  r->object_labels = LabelImage(surfels.width(), surfels.height());
  r->objects.clear();
  // Per surfel label: its root, then its object (-1 until first seen).
  std::vector<int> root_of(st.index_of.size(), -1);
  for (std::size_t l = 1; l < st.index_of.size(); ++l) {
    if (st.index_of[l] >= 0) root_of[l] = uf->Find(st.index_of[l]);
  }
  std::vector<int> object_of_root(st.geometry.size(), -1);
  // Runs of equal surfel labels along each row: one lookup per run.
  const int w = surfels.width();
  for (int v = 0; v < surfels.height(); ++v) {
    const Label* row = surfels.data().data() + surfels.Index(0, v);
    Label* out = r->object_labels.data().data() + surfels.Index(0, v);
    for (int u = 0; u < w;) {
      const Label l = row[u];
      const int u0 = u;
      while (u < w && row[u] == l) ++u;
      if (l == kUnlabeled) continue;
      int& o = object_of_root[root_of[l]];
      if (o < 0) {
        o = static_cast<int>(r->objects.size());
        ObjectHypothesis& h = r->objects.emplace_back();
        h.label = static_cast<Label>(r->objects.size());
        h.min_u_px = h.max_u_px = u0;
        h.min_v_px = h.max_v_px = v;
      }
      ObjectHypothesis& h = r->objects[o];
      std::fill(out + u0, out + u, h.label);
      h.pixel_count += static_cast<std::size_t>(u - u0);
      h.min_u_px = std::min(h.min_u_px, u0);
      h.max_u_px = std::max(h.max_u_px, u - 1);
      h.max_v_px = v;  // rows are visited in increasing order
    }
  }
  for (std::size_t k = 0; k < st.geometry.size(); ++k) {
    const int o = object_of_root[uf->Find(static_cast<int>(k))];
    if (o >= 0) r->objects[o].surfels.push_back(st.geometry[k].id);
  }
  for (ObjectHypothesis& h : r->objects) {
    std::sort(h.surfels.begin(), h.surfels.end());
  }
}

// The container pass (container_rim.h) on the hypotheses found so far:
// `support` indexes result->objects. The support plane is the plane of the
// support hypothesis' largest surfel. Returns the number of joined pairs.
int ContainerPass(const Frame& frame, const GroupingOptions& options,
                  const SegmentationResult& r, int support, GroupingState* st,
                  UnionFind* uf) {
  const std::size_t n = st->geometry.size();
  std::vector<char> eligible(n, 0);
  std::vector<int> group_of(n);
  for (std::size_t k = 0; k < n; ++k) {
    group_of[k] = uf->Find(static_cast<int>(k));
    eligible[k] = !st->small[k];
  }
  int biggest = -1;
  for (const ObjectHypothesis& h : r.objects) {
    if (!h.is_support) continue;
    for (Label id : h.surfels) {
      const int k = st->index_of[id];
      eligible[k] = 0;
      const SurfelGeometry& g = st->geometry[k];
      if (&h == &r.objects[support] && g.has_plane &&
          (biggest < 0 ||
           g.valid_point_count > st->geometry[biggest].valid_point_count)) {
        biggest = k;
      }
    }
  }
  if (biggest < 0) return 0;
  PlaneFit plane;
  plane.normal = st->geometry[biggest].normal;
  plane.offset_m = st->geometry[biggest].offset_m;
  plane.centroid_m = st->geometry[biggest].centroid_m;
  int joined = 0;
  for (const ContainerPair& p :
       FindContainerPairs(frame, r.surfel_labels, r.surfels, st->geometry,
                          st->index_of, eligible, group_of, plane,
                          options.container)) {
    uf->Union(p.near_index, p.far_index);
    ++joined;
  }
  return joined;
}

// Hypotheses again after the container pass. It joins no support or
// background surfel, so their hypotheses are the same surfel sets: their
// flags carry over without refitting (MarkSupportAndBackground).
void RebuildKeepingSupport(const GroupingState& st, UnionFind* uf,
                           int* support, SegmentationResult* r) {
  std::vector<Label> flagged;
  const Label support_surfel = r->objects[*support].surfels.front();
  for (const ObjectHypothesis& h : r->objects) {
    if (h.is_support) flagged.push_back(h.surfels.front());
  }
  BuildHypotheses(st, uf, r);
  for (std::size_t o = 0; o < r->objects.size(); ++o) {
    ObjectHypothesis& h = r->objects[o];
    const Label first = h.surfels.front();  // sorted: the smallest id
    h.is_support =
        std::find(flagged.begin(), flagged.end(), first) != flagged.end();
    if (first == support_surfel) *support = static_cast<int>(o);
  }
}

}  // namespace

Status GroupSurfels(const Frame& frame, const GroupingOptions& options,
                    SegmentationResult* result) {
  std::string why;
  if (!options.IsValid(&why)) {
    return InvalidArgumentError("grouping options: " + why);
  }
  SG_RETURN_IF_ERROR(CheckInput(frame, *result));
  ScopedStageTimer timer(&result->timings, "grouping");
  GroupingState st;
  SG_RETURN_IF_ERROR(
      GatherSurfelGeometry(frame, result->surfel_labels, result->surfels,
                           options.max_points_per_surfel, &st.geometry));
  st.index_of.assign(result->surfel_labels.MaxLabel() + 1, -1);
  for (std::size_t k = 0; k < st.geometry.size(); ++k) {
    st.index_of[st.geometry[k].id] = static_cast<int>(k);
    st.small.push_back(st.geometry[k].valid_point_count <
                       std::max<std::size_t>(options.min_surfel_points, 3));
  }
  st.has_convex.assign(st.geometry.size(), false);
  SG_RETURN_IF_ERROR(BuildAdjacencyGraph(frame, result->surfel_labels,
                                         options.adjacency, &st.graph));
  UnionFind uf(st.geometry.size());
  ConvexityPass(frame, options, &st, &uf);
  if (options.use_coplanarity) {
    CoplanarityPass(frame, result->surfel_labels, options, &st, &uf);
  }
  AttachSmallSurfels(&st, &uf);
  BuildHypotheses(st, &uf, result);
  int support = MarkSupportAndBackground(st.geometry, st.graph,
                                         options.support, &result->objects);
  if (options.container.enabled && support >= 0) {
    st.container = ContainerPass(frame, options, *result, support, &st, &uf);
    if (st.container > 0) RebuildKeepingSupport(st, &uf, &support, result);
  }
  if (!result->message.empty()) result->message += "; ";
  result->message +=
      "grouping: " + std::to_string(st.graph.edges.size()) + " edges (" +
      std::to_string(st.convex) + " convex, " + std::to_string(st.flat) +
      " flat, " + std::to_string(st.concave) + " cut), " +
      std::to_string(st.coplanar) + " co-planar merges, " +
      std::to_string(st.attached) + " small surfels attached, " +
      std::to_string(st.container) + " container rims, support " +
      (support >= 0 ? std::to_string(result->objects[support].label)
                    : std::string("none"));
  return Status::Ok();
}

}  // namespace sg

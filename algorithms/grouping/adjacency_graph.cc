#include "algorithms/grouping/adjacency_graph.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace sg {

bool AdjacencyOptions::IsValid(std::string* why) const {
  if (!(max_distance_m > 0.0f) || !std::isfinite(max_distance_m)) {
    *why = "adjacency.max_distance_m must be a positive distance";
    return false;
  }
  if (window_radius_px < 1 || window_radius_px > 16) {
    *why = "adjacency.window_radius_px must be in [1, 16]";
    return false;
  }
  return true;
}

int AdjacencyGraph::Find(Label a, Label b) const {
  if (a > b) std::swap(a, b);
  auto it = std::lower_bound(
      edges.begin(), edges.end(), std::make_pair(a, b),
      [](const AdjacencyEdge& e, const std::pair<Label, Label>& key) {
        return std::make_pair(e.a, e.b) < key;
      });
  if (it == edges.end() || it->a != a || it->b != b) return -1;
  return static_cast<int>(it - edges.begin());
}

namespace {

// Accumulates edges, minimum distances and contact pixels.
class EdgeCollector {
 public:
  EdgeCollector(std::size_t pixels, AdjacencyGraph* graph)
      : graph_(graph), recorded_(pixels, 0) {
    graph_->edges.clear();
  }

  // Pixels i (label l) and j (label m != l) are closer than delta_adj;
  // record_i is false when i was already recorded for label m.
  void Record(std::uint32_t i, std::uint32_t j, Label l, Label m, float d_sq,
              bool record_i) {
    const std::uint32_t key =
        l < m ? (std::uint32_t{l} << 16) | m : (std::uint32_t{m} << 16) | l;
    // Neighbouring pixels mostly hit the same edge: skip the hash lookup.
    if (key != last_key_ || graph_->edges.empty()) {
      auto [it, inserted] = edge_of_.try_emplace(key, graph_->edges.size());
      if (inserted) {
        AdjacencyEdge& e = graph_->edges.emplace_back();
        e.a = std::min(l, m);
        e.b = std::max(l, m);
        min_sq_.push_back(d_sq);
      }
      last_key_ = key;
      last_edge_ = it->second;
    }
    min_sq_[last_edge_] = std::min(min_sq_[last_edge_], d_sq);
    std::vector<std::uint32_t>& c = graph_->edges[last_edge_].contact_pixels;
    if (record_i) c.push_back(i);
    // A pixel seen from many window positions is recorded once per edge
    // (mostly), keeping the lists short before the final sort.
    if (recorded_[j] != last_edge_ + 1) {
      recorded_[j] = static_cast<std::uint32_t>(last_edge_ + 1);
      c.push_back(j);
    }
  }

  void Finish() {
    for (std::size_t e = 0; e < graph_->edges.size(); ++e) {
      AdjacencyEdge& edge = graph_->edges[e];
      edge.min_distance_m = std::sqrt(min_sq_[e]);
      std::vector<std::uint32_t>& c = edge.contact_pixels;
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
    }
  }

 private:
  AdjacencyGraph* graph_;
  std::unordered_map<std::uint32_t, std::size_t> edge_of_;  // (a << 16) | b
  std::vector<float> min_sq_;                               // per edge
  std::vector<std::uint32_t> recorded_;  // per pixel: 1 + last edge
  std::uint32_t last_key_ = 0;
  std::size_t last_edge_ = 0;
};

// Compares boundary pixel (u, v) with the forward half of its window: each
// pixel pair is visited once, from the earlier of its pixels in raster order.
void ScanWindow(const Frame& frame, const LabelImage& labels, int u, int v,
                int r, float max_sq, EdgeCollector* edges) {
  const std::size_t i = labels.Index(u, v);
  const Label l = labels[i];
  const Eigen::Vector3f& p = frame.points[i];
  Label seen[64];  // labels i was already recorded for
  int n_seen = 0;
  for (int dv = 0; dv <= r && v + dv < labels.height(); ++dv) {
    for (int du = dv == 0 ? 1 : -r; du <= r; ++du) {
      const int uu = u + du;
      if (uu < 0 || uu >= labels.width()) continue;
      const std::size_t j = labels.Index(uu, v + dv);
      const Label m = labels[j];
      if (m == l || m == kUnlabeled || !frame.IsValid(j)) continue;
      const float d_sq = (frame.points[j] - p).squaredNorm();
      if (d_sq >= max_sq) continue;
      const bool first = std::find(seen, seen + n_seen, m) == seen + n_seen;
      if (first && n_seen < 64) seen[n_seen++] = m;
      edges->Record(static_cast<std::uint32_t>(i),
                    static_cast<std::uint32_t>(j), l, m, d_sq, first);
    }
  }
}

// out[u] = 1 for the labelled pixels of a row that have a 4-neighbour of
// another label (frame borders count as the same label): branch-free, so
// the compiler vectorises it; most pixels are interior.
void BoundaryRow(const Label* __restrict row, const Label* __restrict above,
                 const Label* __restrict below, int w,
                 std::uint8_t* __restrict out) {
  if (w == 1) {
    out[0] =
        row[0] != kUnlabeled && ((above != nullptr && above[0] != row[0]) ||
                                 (below != nullptr && below[0] != row[0]));
    return;
  }
  above = above != nullptr ? above : row;
  below = below != nullptr ? below : row;
  out[0] = row[0] != kUnlabeled &&
           (row[1] != row[0] || above[0] != row[0] || below[0] != row[0]);
  for (int u = 1; u + 1 < w; ++u) {
    const Label l = row[u];
    out[u] = static_cast<std::uint8_t>((l != kUnlabeled) &
                                       ((row[u - 1] != l) | (row[u + 1] != l) |
                                        (above[u] != l) | (below[u] != l)));
  }
  const Label l = row[w - 1];
  out[w - 1] = l != kUnlabeled &&
               (row[w - 2] != l || above[w - 1] != l || below[w - 1] != l);
}

}  // namespace

// Only pixels on a label boundary (a 4-neighbour with another label, or 0)
// start a search: any pair of differently labelled pixels within the window
// has a label change between them, so its closest pairs are found from
// there.
Status BuildAdjacencyGraph(const Frame& frame, const LabelImage& labels,
                           const AdjacencyOptions& options,
                           AdjacencyGraph* graph) {
  std::string why;
  if (!options.IsValid(&why)) return InvalidArgumentError(why);
  if (!frame.IsConsistent() || labels.width() != frame.width ||
      labels.height() != frame.height) {
    return InvalidArgumentError("adjacency: label image and frame '" +
                                frame.id + "' differ in size");
  }
  EdgeCollector edges(labels.size(), graph);
  const float max_sq = options.max_distance_m * options.max_distance_m;
  const int w = labels.width(), h = labels.height();
  std::vector<std::uint8_t> starts(w);
  for (int v = 0; v < h; ++v) {
    const Label* row = labels.data().data() + labels.Index(0, v);
    BoundaryRow(row, v > 0 ? row - w : nullptr, v + 1 < h ? row + w : nullptr,
                w, starts.data());
    for (int u = 0; u < w; ++u) {
      if (!starts[u]) continue;
      if (!frame.IsValid(labels.Index(u, v))) continue;
      ScanWindow(frame, labels, u, v, options.window_radius_px, max_sq, &edges);
    }
  }
  edges.Finish();
  std::sort(graph->edges.begin(), graph->edges.end(),
            [](const AdjacencyEdge& x, const AdjacencyEdge& y) {
              return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
            });
  return Status::Ok();
}

}  // namespace sg

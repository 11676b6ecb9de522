#include "algorithms/normals/organized_normals.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace sg {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Zeroth, first and second moments of the valid points of a region. Sums are
// double: over a 640x480 frame, float loses the millimetre differences the
// covariance of a small window depends on. Stored as an array so the
// per-channel loops below compile to packed (2-wide SSE2) double arithmetic.
enum Channel { kN, kX, kY, kZ, kXX, kXY, kXZ, kYY, kYZ, kZZ, kChannels };
struct Moments {
  double v[kChannels];
};
static_assert(kChannels % 2 == 0);
typedef double Double2 __attribute__((vector_size(16)));
inline Double2 Load2(const double* p) {
  Double2 r;
  std::memcpy(&r, p, sizeof(r));
  return r;
}

// Rows of the integral images (row r = sums over pixel rows < r), kept in a
// ring of 2 * max_half + 2 rows: a window of output row v needs integral rows
// v - half and v + half + 1 only, so the ring covers every window of row v
// once rows up to v + max_half + 1 are built. It stays in cache, unlike a
// full 25 MB integral image of ten double channels. Beside the moments, an
// integral of the depth-discontinuity mask tells whether a window holds an
// edge pixel (the windows are shrunk until none does).
class IntegralRows {
 public:
  IntegralRows(const Frame& frame, const std::uint8_t* edge, int max_half)
      : frame_(frame), edge_(edge), stride_(frame.width + 1), ring_(2 * max_half + 2) {
    const std::size_t cells = static_cast<std::size_t>(ring_) * stride_;
    // Per-thread buffers reused across frames: no allocation per call.
    thread_local std::vector<Moments> moments;
    thread_local std::vector<std::int32_t> edges;
    moments.resize(std::max(moments.size(), cells));
    edges.resize(std::max(edges.size(), cells));
    moments_ = moments.data(), edges_ = edges.data();
    std::fill(moments_, moments_ + stride_, Moments{});  // integral row 0
    std::fill(edges_, edges_ + stride_, 0);
  }

  // Builds integral rows up to `row` (inclusive, <= height).
  void BuildUpTo(int row) {
    for (; built_ < row; ++built_) BuildRow(built_ + 1);
  }

  // Sums over the inclusive pixel rectangle [u0, u1] x [v0, v1]; integral
  // rows v0 and v1 + 1 must be in the ring.
  Moments BoxSum(int u0, int v0, int u1, int v1) const {
    const Moments* top = moments_ + Offset(v0);
    const Moments* bottom = moments_ + Offset(v1 + 1);
    const double *a = top[u0].v, *b = top[u1 + 1].v, *c = bottom[u0].v, *d = bottom[u1 + 1].v;
    // Two channels per SSE2 instruction (GCC leaves the scalar loop as it
    // is); the same operations in the same order, so the same bits.
    Moments m;
    for (int k = 0; k < kChannels; k += 2) {
      const Double2 r = ((Load2(d + k) - Load2(b + k)) - Load2(c + k)) + Load2(a + k);
      std::memcpy(m.v + k, &r, sizeof(r));
    }
    return m;
  }
  bool HasEdge(int u0, int v0, int u1, int v1) const {
    const std::int32_t* top = edges_ + Offset(v0);
    const std::int32_t* bottom = edges_ + Offset(v1 + 1);
    return bottom[u1 + 1] - bottom[u0] - top[u1 + 1] + top[u0] != 0;
  }

 private:
  std::size_t Offset(int r) const { return static_cast<std::size_t>(r % ring_) * stride_; }

  // Integral row r from pixel row r - 1 and integral row r - 1.
  void BuildRow(int r) {
    const int w = frame_.width;
    const std::size_t pixel0 = static_cast<std::size_t>(r - 1) * w;
    const Eigen::Vector3f* p = frame_.points.data() + pixel0;
    const std::uint8_t* e = edge_ + pixel0;
    const Moments* above = moments_ + Offset(r - 1) + 1;
    Moments* cur = moments_ + Offset(r) + 1;
    const std::int32_t* edge_above = edges_ + Offset(r - 1) + 1;
    std::int32_t* edge_cur = edges_ + Offset(r) + 1;
    cur[-1] = Moments{}, edge_cur[-1] = 0;
    Moments row{};
    std::int32_t edge_row = 0;
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3f& q = p[u];
      // An invalid point adds zeros (exactly what skipping it did); one
      // non-finite x or y would poison every later sum of the integral.
      const bool valid = Frame::IsValidPoint(q);
      const double x = valid ? q.x() : 0.0, y = valid ? q.y() : 0.0,
                   z = valid ? q.z() : 0.0;
      const double add[kChannels] = {valid ? 1.0 : 0.0, x, y, z, x * x,
                                     x * y, x * z, y * y, y * z, z * z};
      for (int k = 0; k < kChannels; ++k) {
        row.v[k] += add[k];
        cur[u].v[k] = row.v[k] + above[u].v[k];
      }
      edge_row += e[u];
      edge_cur[u] = edge_row + edge_above[u];
    }
  }

  const Frame& frame_;
  const std::uint8_t* edge_;
  int stride_, ring_;
  Moments* moments_;
  std::int32_t* edges_;
  int built_ = 0;
};

// Normal (smallest-eigenvalue eigenvector) of the window covariance. The
// adjugate of a symmetric PSD matrix has the same eigenvectors with
// eigenvalues l2*l3 >= l1*l3 >= l1*l2, so its largest column approximates
// the normal and a power step refines it; this is several times cheaper
// than a full 3x3 eigendecomposition and exact for a plane.
bool NormalOfMoments(const Moments& m, Eigen::Vector3f* normal,
                     float* curvature) {
  const double inv = 1.0 / m.v[kN];
  const double mx = m.v[kX] * inv, my = m.v[kY] * inv, mz = m.v[kZ] * inv;
  // The covariance needs double for the subtraction; the rest is float.
  const float a = static_cast<float>(m.v[kXX] * inv - mx * mx),
              b = static_cast<float>(m.v[kXY] * inv - mx * my),
              c = static_cast<float>(m.v[kXZ] * inv - mx * mz),
              d = static_cast<float>(m.v[kYY] * inv - my * my),
              e = static_cast<float>(m.v[kYZ] * inv - my * mz),
              f = static_cast<float>(m.v[kZZ] * inv - mz * mz);
  Eigen::Matrix3f adj;
  adj << d * f - e * e, c * e - b * f, b * e - c * d,  //
      c * e - b * f, a * f - c * c, b * c - a * e,     //
      b * e - c * d, b * c - a * e, a * d - b * b;
  int best = 0;
  float best_norm = adj.col(0).squaredNorm();
  for (int k = 1; k < 3; ++k) {
    const float s = adj.col(k).squaredNorm();
    if (s > best_norm) best_norm = s, best = k;
  }
  const float trace = a + d + f;
  // l2 * l3 << trace^2 means a rank-1 (line-like) scatter.
  if (!(best_norm > 1e-12f * (trace * trace) * (trace * trace))) return false;
  Eigen::Vector3f n = adj.col(best) * (1.0f / std::sqrt(best_norm));
  n = adj * n;  // one power step: the error shrinks by l1 / l2
  n *= 1.0f / std::sqrt(n.squaredNorm());
  Eigen::Matrix3f cov;
  cov << a, b, c, b, d, e, c, e, f;
  *normal = n;
  *curvature = trace > 0 ? n.dot(cov * n) / trace : 0.0f;
  return true;
}

// 1 at both pixels of every 4-neighbour pair across a depth discontinuity.
void EdgeMask(const Frame& frame, float factor, std::vector<std::uint8_t>* edge) {
  const int w = frame.width, h = frame.height;
  edge->assign(frame.size(), 0);
  std::uint8_t* e = edge->data();
  const Eigen::Vector3f* p = frame.points.data();
  auto jump = [&](std::size_t i, std::size_t j) {
    const float zi = p[i].z(), zj = p[j].z();
    // False when either depth is NaN (the comparison fails).
    return std::fabs(zi - zj) > factor * std::min(zi, zj);
  };
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    for (int u = 0; u + 1 < w; ++u) {
      if (jump(row + u, row + u + 1)) e[row + u] = e[row + u + 1] = 1;
    }
    if (v + 1 == h) break;
    for (int u = 0; u < w; ++u) {
      if (jump(row + u, row + u + w)) e[row + u] = e[row + u + w] = 1;
    }
  }
}

// Pixels next to a discontinuity have no clean window; they copy the normal
// of the 8-neighbour on their own side of the edge (smallest depth change),
// wave by wave, so the normal field reaches up to the edge. Only the pending
// pixels are visited, so the cost is proportional to the edge length.
void FillNearEdges(const Frame& frame, float factor, int waves,
                   std::vector<std::uint8_t>* pending, NormalImage* out) {
  const int w = frame.width, h = frame.height;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < pending->size(); ++i) {
    if ((*pending)[i]) todo.push_back(i);
  }
  std::vector<std::pair<std::size_t, std::size_t>> copies;
  for (int wave = 0; wave < waves && !todo.empty(); ++wave) {
    copies.clear();
    for (const std::size_t i : todo) {
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      const float zi = frame.points[i].z();
      float best_dz = factor * zi;
      std::size_t best = i;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
          const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
          if ((*pending)[j] || !out->IsValid(j)) continue;
          const float dz = std::fabs(frame.points[j].z() - zi);
          if (dz <= best_dz) best_dz = dz, best = j;
        }
      }
      if (best != i) copies.emplace_back(i, best);
    }
    if (copies.empty()) break;
    for (const auto& [i, j] : copies) {
      out->normals[i] = out->normals[j];
      out->curvature[i] = out->curvature[j];
      (*pending)[i] = 0;
    }
    std::erase_if(todo, [&](std::size_t i) { return !(*pending)[i]; });
  }
}

}  // namespace

bool NormalOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(support_radius_m > 0)) return fail("normals.support_radius_m must be > 0");
  if (min_half_window_px < 1) return fail("normals.min_half_window_px must be >= 1");
  if (max_half_window_px < min_half_window_px || max_half_window_px > 50)
    return fail("normals.max_half_window_px must be in [min_half_window_px, 50]");
  if (!(max_depth_change_factor > 0))
    return fail("normals.max_depth_change_factor must be > 0");
  if (!(min_valid_fraction > 0 && min_valid_fraction <= 1))
    return fail("normals.min_valid_fraction must be in (0, 1]");
  return true;
}

std::size_t NormalImage::CountValid() const {
  return static_cast<std::size_t>(std::count_if(
      normals.begin(), normals.end(),
      [](const Eigen::Vector3f& n) { return std::isfinite(n.x()); }));
}

Status EstimateOrganizedNormals(const Frame& frame, const NormalOptions& options,
                                NormalImage* out) {
  std::string why;
  if (!options.IsValid(&why)) return InvalidArgumentError(why);
  if (!frame.IsConsistent() || frame.width == 0 || frame.height == 0) {
    return InvalidArgumentError("frame '" + frame.id +
                                "' is empty or its sizes disagree");
  }
  const int w = frame.width, h = frame.height;
  const std::size_t n = frame.size();
  out->width = w;
  out->height = h;
  out->normals.assign(n, Eigen::Vector3f(kNaN, kNaN, kNaN));
  out->curvature.assign(n, kNaN);

  thread_local std::vector<std::uint8_t> edge, pending;
  EdgeMask(frame, options.max_depth_change_factor, &edge);
  pending.assign(n, 0);
  IntegralRows integral(frame, edge.data(), options.max_half_window_px);
  const float radius_px_at_1m = options.support_radius_m * frame.intrinsics.fx_px;
  for (int v = 0; v < h; ++v) {
    integral.BuildUpTo(std::min(h, v + options.max_half_window_px + 1));
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const Eigen::Vector3f& p = frame.points[i];
      if (!Frame::IsValidPoint(p)) continue;
      // round-half-up of a positive value (= lround here), without the
      // libm call per pixel.
      int half = static_cast<int>(radius_px_at_1m / p.z() + 0.5f);
      half = std::clamp(half, options.min_half_window_px, options.max_half_window_px);
      // The largest half-size whose window holds no discontinuity pixel,
      // hence neither side of any jump (the chessboard distance to the
      // nearest edge pixel minus one).
      int u0, u1, v0, v1;
      for (;; --half) {
        u0 = std::max(0, u - half), u1 = std::min(w - 1, u + half);
        v0 = std::max(0, v - half), v1 = std::min(h - 1, v + half);
        if (half < options.min_half_window_px || !integral.HasEdge(u0, v0, u1, v1)) break;
      }
      if (half < options.min_half_window_px) {
        pending[i] = 1;
        continue;
      }
      const Moments m = integral.BoxSum(u0, v0, u1, v1);
      const double area = static_cast<double>(2 * half + 1) * (2 * half + 1);
      if (m.v[kN] < 3 || m.v[kN] < options.min_valid_fraction * area) continue;
      Eigen::Vector3f normal;
      float curvature;
      if (!NormalOfMoments(m, &normal, &curvature)) continue;
      if (normal.dot(p) > 0) normal = -normal;  // towards the camera
      out->normals[i] = normal;
      out->curvature[i] = curvature;
    }
  }
  FillNearEdges(frame, options.max_depth_change_factor,
                options.max_half_window_px + 1, &pending, out);
  return Status::Ok();
}

}  // namespace sg

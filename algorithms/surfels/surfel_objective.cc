#include "algorithms/surfels/surfel_objective.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "algorithms/core/check.h"
#include "algorithms/core/simd_clones.h"
#include "algorithms/surfels/fast_angles.h"
#include "algorithms/surfels/run_sums.h"

namespace sg {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Bin of an angle in [lo, lo + span) with num_bins / span precomputed;
// values at the top edge (and rounding beyond it) go to the last bin.
inline std::uint8_t Bin(float value, float lo, float bins_per_rad, int num_bins) {
  const int b = static_cast<int>((value - lo) * bins_per_rad);
  return static_cast<std::uint8_t>(std::clamp(b, 0, num_bins - 1));
}

// atan2 for the alpha bin: FastAtan2 with its sign and quadrant choices as
// selects rather than branches (for a plane rho's sign is noise, so a branch
// on it mispredicts half the time).
inline float BranchlessAtan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = std::max(ax, ay), mn = std::min(ax, ay);
  const float a = mn / std::max(mx, 1e-30f), s = a * a;  // 0 when both are 0
  float r = ((((-0.0134804f * s + 0.0574773f) * s - 0.1212390f) * s + 0.1956359f) * s -
             0.3329946f) * s * a + 0.9999956f * a;
  r = ay > ax ? 0.5f * kPi - r : r;
  r = x < 0.0f ? kPi - r : r;
  return std::copysign(r, y);
}

// The bins of Eq. 5 with the cross products of the VFH angle expanded:
// with |n_k| = 1, w = n_k x (v_n x n_k) = v_n - (n_k . v_n) n_k, so
// |w|^2 = |v_n|^2 - cos(psi)^2 and w . n_i = cos(phi) - cos(psi) tau.
inline std::array<std::uint8_t, 3> BinsOf(const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                                          const Eigen::Vector3f& centroid,
                                          const Eigen::Vector3f& surfel_normal,
                                          int num_bins) {
  const Eigen::Vector3f v = p - centroid;
  const float d2 = v.squaredNorm();
  // At the centroid itself v_n is undefined; a zero vector gives
  // phi = psi = pi/2 and alpha = atan2(0, tau), the values of a point on
  // the surfel's tangent plane.
  const bool defined = d2 > 1e-18f;
  const float inv_d = defined ? 1.0f / std::sqrt(d2) : 0.0f;
  const float cos_phi = n.dot(v) * inv_d;
  const float cos_psi = surfel_normal.dot(v) * inv_d;
  const float tau = surfel_normal.dot(n);
  const float w2 = (defined ? 1.0f : 0.0f) - cos_psi * cos_psi;
  const float rho = w2 > 1e-18f ? (cos_phi - cos_psi * tau) / std::sqrt(w2) : 0.0f;
  const float per_rad = static_cast<float>(num_bins) / kPi;
  return {Bin(FastAcos(cos_phi), 0.0f, per_rad, num_bins),
          Bin(FastAcos(cos_psi), 0.0f, per_rad, num_bins),
          Bin(BranchlessAtan2(rho, tau), -kPi, 0.5f * per_rad, num_bins)};
}

// BinsOf for the n <= kRunChunk points of one run of a surfel (one
// reference): deinterleaved into SoA first, then every point in one loop
// the compiler vectorises (every select has both sides safe to evaluate).
// The same arithmetic as BinsOf.
constexpr int kRunChunk = 256;

SG_AVX2_CLONES void RunBins(const Eigen::Vector3f* p, const Eigen::Vector3f* nrm, int n,
             const Eigen::Vector3f& c, const Eigen::Vector3f& nk, int num_bins,
             std::int32_t* __restrict out) {
  alignas(16) float vx[kRunChunk], vy[kRunChunk], vz[kRunChunk];
  alignas(16) float nx[kRunChunk], ny[kRunChunk], nz[kRunChunk];
  for (int j = 0; j < n; ++j) {
    vx[j] = p[j].x() - c.x(), vy[j] = p[j].y() - c.y(), vz[j] = p[j].z() - c.z();
    nx[j] = nrm[j].x(), ny[j] = nrm[j].y(), nz[j] = nrm[j].z();
  }
  const float kx = nk.x(), ky = nk.y(), kz = nk.z();
  const float per_rad = static_cast<float>(num_bins) / kPi, half = 0.5f * per_rad;
  const int top = num_bins - 1;
  for (int j = 0; j < n; ++j) {
    const float d2 = vx[j] * vx[j] + vy[j] * vy[j] + vz[j] * vz[j];
    const float defined = d2 > 1e-18f ? 1.0f : 0.0f;
    const float inv_d = defined / std::sqrt(std::max(d2, 1e-18f));
    const float cos_phi = (nx[j] * vx[j] + ny[j] * vy[j] + nz[j] * vz[j]) * inv_d;
    const float cos_psi = (kx * vx[j] + ky * vy[j] + kz * vz[j]) * inv_d;
    const float tau = kx * nx[j] + ky * ny[j] + kz * nz[j];
    const float w2 = defined - cos_psi * cos_psi;
    const float has_w = w2 > 1e-18f ? 1.0f : 0.0f;
    const float rho = has_w * (cos_phi - cos_psi * tau) / std::sqrt(std::max(w2, 1e-18f));
    const int bp = static_cast<int>(FastAcos(cos_phi) * per_rad);
    const int bs = static_cast<int>(FastAcos(cos_psi) * per_rad);
    const int ba = static_cast<int>((BranchlessAtan2(rho, tau) + kPi) * half);
    out[j] = std::min(std::max(bp, 0), top);
    out[kRunChunk + j] = std::min(std::max(bs, 0), top);
    out[2 * kRunChunk + j] = std::min(std::max(ba, 0), top);
  }
}

// The sums of one run of a surfel's pixels (x, y, z per vector; the fourth
// lane is 0), each channel added in pixel order (run_sums.h). `readable`:
// how many points each array holds from the run's first pixel on.
struct RunSum {
  Double4 p = {}, n = {}, lab = {};
  double beta = 0.0;
};

SG_AVX2_CLONES void SumRun(
    const Eigen::Vector3f* __restrict p, const Eigen::Vector3f* __restrict nrm,
    const Eigen::Vector3f* __restrict lab, const float* __restrict beta, std::size_t len,
    std::size_t readable, RunSum* out) {
  Double4 sp = {}, sn = {}, sl = {};
  double sb = 0.0;
  for (std::size_t j = 0; j < len; ++j) {
    const bool next = j + 1 < readable;
    Double4 vp, vn, vl;
    LoadXyz(p + j, next, &vp);
    LoadXyz(nrm + j, next, &vn);
    LoadXyz(lab + j, next, &vl);
    sp += vp, sn += vn, sl += vl;
    sb += beta[j];
  }
  out->p = sp, out->n = sn, out->lab = sl, out->beta = sb;
}

}  // namespace

std::array<std::uint8_t, 3> PointBins(const Eigen::Vector3f& p,
                                      const Eigen::Vector3f& n,
                                      const Eigen::Vector3f& centroid,
                                      const Eigen::Vector3f& surfel_normal,
                                      int num_bins) {
  return BinsOf(p, n, centroid, surfel_normal, num_bins);
}

SurfelObjective::SurfelObjective(const Frame& frame, const NormalImage& normals,
                                 const PointFeatures& features,
                                 LabelImage labels, int num_bins)
    : frame_(frame), normals_(normals), features_(features),
      labels_(std::move(labels)), num_bins_(num_bins),
      inv_sqrt_bins_(1.0 / std::sqrt(static_cast<double>(num_bins))) {
  SG_CHECK(labels_.size() == frame.size() && num_bins >= 2 && num_bins <= 255);
  const std::size_t k1 = static_cast<std::size_t>(labels_.MaxLabel()) + 1;
  point_bins_.assign(frame.size(), {0, 0, 0});
  slot_.assign(frame.size(), 0);
  members_.assign(k1, {});
  count_.assign(k1, 0);
  sum_p_.assign(k1, Eigen::Vector3d::Zero());
  sum_n_.assign(k1, Eigen::Vector3d::Zero());
  sum_lab_.assign(k1, Eigen::Vector3d::Zero());
  sum_beta_.assign(k1, 0.0);
  reference_.assign(k1, Reference{});
  hist_.assign(k1, Histograms{std::vector<std::uint32_t>(3 * num_bins, 0), {0, 0, 0}});
  // Two raster passes over the contiguous per-pixel arrays: sums first, so
  // that every surfel's reference is its initial geometry, then each point's
  // bins against its surfel's reference (the members in raster order, as
  // adding the points one by one would give them). Sums are taken per run
  // of equal labels in registers, and sum_j H_j^2 from the finished bins.
  const std::size_t n = labels_.size();
  const Label* lab = labels_.data().data();
  for (std::size_t i = 0; i < n;) {
    const Label k = lab[i];
    if (k == kUnlabeled) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < n && lab[j] == k) ++j;
    for (std::size_t q = i; q < j; ++q) {
      SG_CHECK(features.valid[q]) << "labelled pixel " << q << " has no normal";
    }
    RunSum s;
    SumRun(&frame.points[i], &normals.normals[i], &features.lab[i], &features.beta_rad[i],
           j - i, n - i, &s);
    count_[k] += j - i;
    sum_p_[k] += Eigen::Vector3d(s.p[0], s.p[1], s.p[2]);
    sum_n_[k] += Eigen::Vector3d(s.n[0], s.n[1], s.n[2]);
    sum_lab_[k] += Eigen::Vector3d(s.lab[0], s.lab[1], s.lab[2]);
    sum_beta_[k] += s.beta;
    i = j;
  }
  for (std::size_t k = 1; k < k1; ++k) {
    if (count_[k] == 0) continue;
    members_[k].resize(count_[k]);
    reference_[k] = {LiveCentroid(static_cast<Label>(k)),
                     LiveMeanNormal(static_cast<Label>(k))};
  }
  const int nb = num_bins_;
  const int w = labels_.width();
  std::vector<std::uint32_t> filled(k1, 0);  // members written so far
  alignas(32) std::int32_t b[3 * kRunChunk];
  for (std::size_t i = 0; i < n;) {
    // A run of equal labels within one row (at most kRunChunk points): one
    // reference, one kernel call.
    const Label k = lab[i];
    const std::size_t row_end = (i / w + 1) * static_cast<std::size_t>(w);
    const std::size_t limit = std::min(row_end, i + kRunChunk);
    std::size_t end = i + 1;
    while (end < limit && lab[end] == k) ++end;
    if (k != kUnlabeled) {
      const int len = static_cast<int>(end - i);
      RunBins(&frame.points[i], &normals.normals[i], len, reference_[k].centroid,
              reference_[k].normal, nb, b);
      std::uint32_t* bins = hist_[k].bins.data();
      std::uint32_t* members = members_[k].data();
      std::uint32_t slot = filled[k];
      for (int j = 0; j < len; ++j) {
        const std::size_t pix = i + j;
        const std::array<std::uint8_t, 3> pb = {static_cast<std::uint8_t>(b[j]),
                                                static_cast<std::uint8_t>(b[kRunChunk + j]),
                                                static_cast<std::uint8_t>(b[2 * kRunChunk + j])};
        slot_[pix] = slot;
        members[slot++] = static_cast<std::uint32_t>(pix);
        point_bins_[pix] = pb;
        ++bins[pb[0]], ++bins[nb + pb[1]], ++bins[2 * nb + pb[2]];
      }
      filled[k] = slot;
    }
    i = end;
  }
  for (std::size_t k = 1; k < k1; ++k) {
    Histograms& h = hist_[k];
    for (int c = 0; c < 3; ++c) {
      double sq = 0.0;
      for (int j = 0; j < nb; ++j) sq += static_cast<double>(h.bins[c * nb + j]) * h.bins[c * nb + j];
      h.sum_sq[c] = sq;
    }
  }
  ResumCost();
}

double SurfelObjective::SurfelTerm(Label k) const {
  if (count_[k] == 0) return 0.0;
  const std::array<double, 3>& s = hist_[k].sum_sq;
  return (std::sqrt(s[0]) + std::sqrt(s[1]) + std::sqrt(s[2])) * inv_sqrt_bins_ /
         static_cast<double>(count_[k]);
}

Eigen::Vector3f SurfelObjective::MeanLab(Label k) const {
  if (count_[k] == 0) return Eigen::Vector3f::Zero();
  return (sum_lab_[k] / static_cast<double>(count_[k])).cast<float>();
}
float SurfelObjective::MeanBeta(Label k) const {
  return count_[k] ? static_cast<float>(sum_beta_[k] / count_[k]) : 0.0f;
}
Eigen::Vector3f SurfelObjective::LiveCentroid(Label k) const {
  if (count_[k] == 0) return Eigen::Vector3f::Zero();
  return (sum_p_[k] / static_cast<double>(count_[k])).cast<float>();
}
Eigen::Vector3f SurfelObjective::LiveMeanNormal(Label k) const {
  const double norm = sum_n_[k].norm();
  if (!(norm > 0)) return Eigen::Vector3f::UnitZ();
  return (sum_n_[k] / norm).cast<float>();
}

inline void SurfelObjective::CountBins(const std::array<std::uint8_t, 3>& b, Histograms* h) const {
  for (int c = 0; c < 3; ++c) {
    std::uint32_t& bin = h->bins[c * num_bins_ + b[c]];
    h->sum_sq[c] += 2.0 * bin + 1.0;  // (x + 1)^2 - x^2
    ++bin;
  }
}

void SurfelObjective::AddPoint(std::size_t i, Label k) {
  const Reference& ref = reference_[k];
  const std::array<std::uint8_t, 3> b =
      BinsOf(frame_.points[i], normals_.normals[i], ref.centroid, ref.normal, num_bins_);
  point_bins_[i] = b;
  CountBins(b, &hist_[k]);
  slot_[i] = static_cast<std::uint32_t>(members_[k].size());
  members_[k].push_back(static_cast<std::uint32_t>(i));
  ++count_[k];
  sum_p_[k] += frame_.points[i].cast<double>();
  sum_n_[k] += normals_.normals[i].cast<double>();
  sum_lab_[k] += features_.lab[i].cast<double>();
  sum_beta_[k] += features_.beta_rad[i];
}

void SurfelObjective::RemovePoint(std::size_t i, Label k) {
  const std::array<std::uint8_t, 3>& b = point_bins_[i];
  Histograms& h = hist_[k];
  for (int c = 0; c < 3; ++c) {
    std::uint32_t& bin = h.bins[c * num_bins_ + b[c]];
    h.sum_sq[c] -= 2.0 * bin - 1.0;  // x^2 - (x - 1)^2
    --bin;
  }
  std::vector<std::uint32_t>& m = members_[k];
  const std::uint32_t last = m.back();
  m[slot_[i]] = last;
  slot_[last] = slot_[i];
  m.pop_back();
  --count_[k];
  sum_p_[k] -= frame_.points[i].cast<double>();
  sum_n_[k] -= normals_.normals[i].cast<double>();
  sum_lab_[k] -= features_.lab[i].cast<double>();
  sum_beta_[k] -= features_.beta_rad[i];
}

void SurfelObjective::Move(std::size_t i, Label to) {
  const Label from = labels_[i];
  SG_CHECK(from != kUnlabeled && to != kUnlabeled && to < count_.size());
  if (from == to) return;
  cost_ -= SurfelTerm(from) + SurfelTerm(to);
  RemovePoint(i, from);
  labels_[i] = to;
  AddPoint(i, to);
  cost_ += SurfelTerm(from) + SurfelTerm(to);
}

void SurfelObjective::RebuildHistograms(Label k) {
  cost_ -= SurfelTerm(k);
  Histograms& h = hist_[k];
  std::fill(h.bins.begin(), h.bins.end(), 0u);
  h.sum_sq = {0, 0, 0};
  const Reference& ref = reference_[k];
  for (const std::uint32_t i : members_[k]) {
    const std::array<std::uint8_t, 3> b = BinsOf(
        frame_.points[i], normals_.normals[i], ref.centroid, ref.normal, num_bins_);
    point_bins_[i] = b;
    CountBins(b, &h);
  }
  cost_ += SurfelTerm(k);
}

std::vector<std::pair<Label, SurfelObjective::Reference>>
SurfelObjective::RefreshReferences(const std::vector<Label>& surfels,
                                   float max_shift_m, float max_turn_rad) {
  std::vector<std::pair<Label, Reference>> old;
  const float min_cos = std::cos(max_turn_rad);
  for (const Label k : surfels) {
    if (count_[k] == 0) continue;
    const Eigen::Vector3f c = LiveCentroid(k), n = LiveMeanNormal(k);
    const Reference& ref = reference_[k];
    if ((c - ref.centroid).norm() <= max_shift_m && n.dot(ref.normal) >= min_cos) {
      continue;
    }
    old.emplace_back(k, ref);
    reference_[k] = {c, n};
    RebuildHistograms(k);
  }
  return old;
}

void SurfelObjective::RestoreReferences(
    const std::vector<std::pair<Label, Reference>>& old) {
  for (const auto& [k, ref] : old) {
    reference_[k] = ref;
    RebuildHistograms(k);
  }
}

void SurfelObjective::ResumCost() {
  cost_ = 0.0;
  for (std::size_t k = 1; k < count_.size(); ++k) cost_ += SurfelTerm(static_cast<Label>(k));
}

}  // namespace sg

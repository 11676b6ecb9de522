#include "algorithms/surfels/surfel_builder.h"

#include <algorithm>
#include <array>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "algorithms/core/simd_clones.h"
#include "algorithms/surfels/run_sums.h"

namespace sg {
namespace {

// Sums over a surfel's pixels. The vectors hold x, y, z (fourth lane
// unused) and xx, xy, xz, yy | yz, zz; each channel is added in pixel order
// exactly as a scalar loop would, so every clone gives the same bits.
struct Accumulator {
  double n = 0;
  Double4 sum_p = {};
  Double4 sum_pp0 = {};  // xx, xy, xz, yy
  Double2 sum_pp1 = {};  // yz, zz
  Double4 sum_n = {};
  Double4 sum_lab = {};
  double sum_beta = 0;
};

// One run of equal labels [u0, u1) of row v (pixel indices i0 + u - u0):
// the sums, and the pixel and boundary lists. Invalid normals or features
// add zero (the sums start at +0 and x + 0 == x for every sum reached).
SG_AVX2_CLONES void AccumulateRun(
    const Eigen::Vector3f* __restrict points, const Eigen::Vector3f* __restrict normals,
    const std::uint8_t* __restrict features_valid, const Eigen::Vector3f* __restrict lab_px,
    const float* __restrict beta, std::size_t i0, std::size_t len, std::size_t size,
    Accumulator* a) {
  Double4 sp = {}, spp0 = {}, sn = {}, sl = {};
  Double2 spp1 = {};
  double sb = 0.0;
  for (std::size_t j = 0; j < len; ++j) {
    const std::size_t i = i0 + j;
    const bool next = i + 1 < size;
    Double4 p, vn, vl;
    LoadXyz(points + i, next, &p);
    sp += p;
    // xx, xy, xz, yy and yz, zz: the products of the scalar formulas.
    spp0 += __builtin_shufflevector(p, p, 0, 0, 0, 1) *
            __builtin_shufflevector(p, p, 0, 1, 2, 1);
    spp1 += Double2{p[1], p[2]} * Double2{p[2], p[2]};
    const bool nv = std::isfinite(normals[i].x());
    LoadXyz(normals + i, next, &vn);
    sn += nv ? vn : Double4{};
    const bool fv = features_valid[i] != 0;
    LoadXyz(lab_px + i, next, &vl);
    sl += fv ? vl : Double4{};
    sb += fv ? static_cast<double>(beta[i]) : 0.0;
  }
  a->n += static_cast<double>(len);
  a->sum_p += sp, a->sum_pp0 += spp0, a->sum_pp1 += spp1;
  a->sum_n += sn, a->sum_lab += sl, a->sum_beta += sb;
}

// out[u] = 1 for the pixels of row v that are not interior (interior: not
// on the frame border, four equal 4-neighbours): IsSurfelBoundaryPixel for a
// whole row, branch-free over the inner columns, so the compiler vectorises
// it.
void BoundaryRow(const Label* __restrict lab, int w, int h, int v, std::uint8_t* __restrict out) {
  if (v == 0 || v + 1 == h || w < 3) {
    std::fill(out, out + w, std::uint8_t{1});
    return;
  }
  const Label* __restrict row = lab + static_cast<std::size_t>(v) * w;
  const Label* __restrict above = row - w;
  const Label* __restrict below = row + w;
  out[0] = out[w - 1] = 1;
  for (int u = 1; u + 1 < w; ++u) {
    const Label l = row[u];
    out[u] = static_cast<std::uint8_t>((row[u - 1] != l) | (row[u + 1] != l) | (above[u] != l) |
                                       (below[u] != l));
  }
}

}  // namespace

void BuildSurfels(const Frame& frame, const NormalImage& normals,
                  const PointFeatures& features, const LabelImage& labels,
                  std::vector<Surfel>* surfels) {
  const std::size_t k1 = static_cast<std::size_t>(labels.MaxLabel()) + 1;
  std::vector<Surfel> all(k1);
  std::vector<Accumulator> acc(k1);
  {
    // Sizes first, so each pixel list is allocated once.
    std::vector<std::uint32_t> count(k1, 0);
    for (const Label l : labels.data()) ++count[l];
    for (std::size_t k = 1; k < k1; ++k) all[k].pixels.reserve(count[k]);
  }
  // Runs of equal labels along each row are summed in a local accumulator
  // and added to the surfel's once (no store-to-load chain per pixel).
  const int w = labels.width(), h = labels.height();
  const Label* lab = labels.data().data();
  std::vector<std::uint8_t> boundary(w);
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    BoundaryRow(lab, w, h, v, boundary.data());
    for (int u = 0; u < w;) {
      const Label l = lab[row + u];
      if (l == kUnlabeled) {
        ++u;
        continue;
      }
      Surfel& s = all[l];
      const int u0 = u;
      while (u < w && lab[row + u] == l) ++u;
      const std::size_t first = s.pixels.size();
      s.pixels.resize(first + (u - u0));
      std::iota(s.pixels.begin() + first, s.pixels.end(), static_cast<std::uint32_t>(row + u0));
      for (int x = u0; x < u; ++x) {
        if (boundary[x]) s.boundary.push_back(static_cast<std::uint32_t>(row + x));
      }
      // The run's sums, then added to the surfel's in the same order as
      // one accumulator per run would.
      Accumulator run;
      AccumulateRun(frame.points.data(), normals.normals.data(), features.valid.data(),
                    features.lab.data(), features.beta_rad.data(), row + u0,
                    static_cast<std::size_t>(u - u0), frame.size(), &run);
      Accumulator& total = acc[l];
      total.n += run.n;
      total.sum_p += run.sum_p;
      total.sum_pp0 += run.sum_pp0;
      total.sum_pp1 += run.sum_pp1;
      total.sum_n += run.sum_n;
      total.sum_lab += run.sum_lab;
      total.sum_beta += run.sum_beta;
    }
  }
  surfels->clear();
  for (std::size_t k = 1; k < k1; ++k) {
    if (all[k].pixels.empty()) continue;
    Surfel& s = all[k];
    const Accumulator& a = acc[k];
    s.id = static_cast<Label>(k);
    const Eigen::Vector3d sum_p(a.sum_p[0], a.sum_p[1], a.sum_p[2]);
    const Eigen::Vector3d sum_n(a.sum_n[0], a.sum_n[1], a.sum_n[2]);
    const Eigen::Vector3d sum_lab(a.sum_lab[0], a.sum_lab[1], a.sum_lab[2]);
    const Eigen::Vector3d c = sum_p / a.n;
    s.centroid_m = c.cast<float>();
    s.mean_normal = sum_n.norm() > 0 ? sum_n.normalized().cast<float>()
                                       : Eigen::Vector3f(-c.normalized().cast<float>());
    Eigen::Matrix3d sum_pp;
    const double xx = a.sum_pp0[0], xy = a.sum_pp0[1], xz = a.sum_pp0[2];
    const double yy = a.sum_pp0[3], yz = a.sum_pp1[0], zz = a.sum_pp1[1];
    sum_pp << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    const Eigen::Matrix3d cov = sum_pp / a.n - c * c.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3f plane_normal = eig.eigenvectors().col(0).cast<float>();
    if (plane_normal.dot(s.mean_normal) < 0) plane_normal = -plane_normal;
    s.plane = Eigen::Hyperplane<float, 3>(plane_normal, s.centroid_m);
    s.mean_lab = (sum_lab / a.n).cast<float>();
    s.mean_beta_rad = static_cast<float>(a.sum_beta / a.n);
    surfels->push_back(std::move(s));
  }
}

}  // namespace sg

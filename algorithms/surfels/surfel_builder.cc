#include "algorithms/surfels/surfel_builder.h"

#include <array>

#include <Eigen/Eigenvalues>

namespace sg {
namespace {

struct Accumulator {
  double n = 0;
  Eigen::Vector3d sum_p = Eigen::Vector3d::Zero();
  // The upper triangle of sum p p^T: xx, xy, xz, yy, yz, zz.
  std::array<double, 6> sum_pp{0, 0, 0, 0, 0, 0};
  Eigen::Vector3d sum_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_lab = Eigen::Vector3d::Zero();
  double sum_beta = 0;
};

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
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w;) {
      const Label l = labels.at(u, v);
      if (l == kUnlabeled) {
        ++u;
        continue;
      }
      Surfel& s = all[l];
      Accumulator a;
      for (; u < w && labels.at(u, v) == l; ++u) {
        const std::size_t i = labels.Index(u, v);
        s.pixels.push_back(static_cast<std::uint32_t>(i));
        // Interior pixels with four equal neighbours are the common case.
        const bool interior = u > 0 && v > 0 && u + 1 < w && v + 1 < h && lab[i - 1] == l &&
                              lab[i + 1] == l && lab[i - w] == l && lab[i + w] == l;
        if (!interior) s.boundary.push_back(static_cast<std::uint32_t>(i));
        const Eigen::Vector3d p = frame.points[i].cast<double>();
        a.n += 1;
        a.sum_p += p;
        a.sum_pp[0] += p.x() * p.x(), a.sum_pp[1] += p.x() * p.y(), a.sum_pp[2] += p.x() * p.z();
        a.sum_pp[3] += p.y() * p.y(), a.sum_pp[4] += p.y() * p.z(), a.sum_pp[5] += p.z() * p.z();
        if (normals.IsValid(i)) a.sum_n += normals.normals[i].cast<double>();
        if (features.valid[i]) {
          a.sum_lab += features.lab[i].cast<double>();
          a.sum_beta += features.beta_rad[i];
        }
      }
      Accumulator& total = acc[l];
      total.n += a.n;
      total.sum_p += a.sum_p;
      for (int c = 0; c < 6; ++c) total.sum_pp[c] += a.sum_pp[c];
      total.sum_n += a.sum_n;
      total.sum_lab += a.sum_lab;
      total.sum_beta += a.sum_beta;
    }
  }
  surfels->clear();
  for (std::size_t k = 1; k < k1; ++k) {
    if (all[k].pixels.empty()) continue;
    Surfel& s = all[k];
    const Accumulator& a = acc[k];
    s.id = static_cast<Label>(k);
    const Eigen::Vector3d c = a.sum_p / a.n;
    s.centroid_m = c.cast<float>();
    s.mean_normal = a.sum_n.norm() > 0 ? a.sum_n.normalized().cast<float>()
                                       : Eigen::Vector3f(-c.normalized().cast<float>());
    Eigen::Matrix3d sum_pp;
    sum_pp << a.sum_pp[0], a.sum_pp[1], a.sum_pp[2], a.sum_pp[1], a.sum_pp[3], a.sum_pp[4],
        a.sum_pp[2], a.sum_pp[4], a.sum_pp[5];
    const Eigen::Matrix3d cov = sum_pp / a.n - c * c.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3f plane_normal = eig.eigenvectors().col(0).cast<float>();
    if (plane_normal.dot(s.mean_normal) < 0) plane_normal = -plane_normal;
    s.plane = Eigen::Hyperplane<float, 3>(plane_normal, s.centroid_m);
    s.mean_lab = (a.sum_lab / a.n).cast<float>();
    s.mean_beta_rad = static_cast<float>(a.sum_beta / a.n);
    surfels->push_back(std::move(s));
  }
}

}  // namespace sg

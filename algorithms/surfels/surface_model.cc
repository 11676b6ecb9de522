#include "algorithms/surfels/surface_model.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <ceres/ceres.h>

namespace sg {
namespace {

// The robust loss is applied inside the cost functions, one residual block
// per surfel (not one per point): Ceres' per-block bookkeeping (validity
// checks, loss correction, Jacobian scatter) cost ~1 400 instructions per
// point and evaluation, 20x the residual itself. Each point's 4-vector
// r = (r_d, r_n) is scaled to r~ = w(s) r with s = |r|^2 and
// w(s) = sqrt(rho(s) / s), so |r~|^2 = rho(s) and Ceres' cost
// 1/2 sum |r~|^2 is the robust cost 1/2 sum rho(s_i) exactly, as with a
// per-point LossFunction; the Jacobian is the exact one of r~,
// dr~ = (w I + 2 w'(s) r r^T) dr (a Gauss-Newton model of the same cost,
// not Triggs' correction, so the LM path, not the objective, differs).
void RobustScale(RobustLoss loss, double s, double* w, double* dw_ds) {
  double g, dg;  // g = rho(s) / s = w^2 and dg/ds
  if (loss == RobustLoss::kCauchy) {
    if (s < 1e-5) {  // series of log1p(s) / s: no 0 / 0
      g = 1.0 - s / 2.0 + s * s / 3.0;
      dg = -0.5 + 2.0 * s / 3.0;
    } else {
      const double l = std::log1p(s);
      g = l / s;
      dg = (s / (1.0 + s) - l) / (s * s);
    }
  } else if (s <= 1.0) {
    g = 1.0, dg = 0.0;
  } else {
    const double r = std::sqrt(s);
    g = (2.0 * r - 1.0) / s;
    dg = (1.0 - r) / (s * s);
  }
  *w = std::sqrt(g);
  *dw_ds = dg / (2.0 * *w);
}

// Scales one point's residuals r (4) and, when jac is given, its 4 x P
// row-major Jacobian in place (RobustScale above).
template <int P>
void ApplyRobustScale(RobustLoss loss, double* r, double* jac) {
  const double s = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
  double w, dw;
  RobustScale(loss, s, &w, &dw);
  if (jac != nullptr) {
    double rj[P];  // r^T J
    for (int c = 0; c < P; ++c) {
      rj[c] = r[0] * jac[c] + r[1] * jac[P + c] + r[2] * jac[2 * P + c] + r[3] * jac[3 * P + c];
    }
    for (int k = 0; k < 4; ++k) {
      for (int c = 0; c < P; ++c) jac[k * P + c] = w * jac[k * P + c] + 2.0 * dw * r[k] * rj[c];
    }
  }
  for (int k = 0; k < 4; ++k) r[k] *= w;
}

// The plane (n, offset) against every sample point: per point
// r_d = (n . p + offset) / s_d, r_n = (n - n_i) / s_n, robustly scaled.
// Analytic Jacobians: d r_d / d n = p / s_d, d r_d / d offset = 1 / s_d,
// d r_n / d n = I / s_n.
class PlaneSampleCost final : public ceres::CostFunction {
 public:
  PlaneSampleCost(const std::vector<FitPoint>* points, double inv_sn, RobustLoss loss)
      : points_(points), inv_sn_(inv_sn), loss_(loss) {
    set_num_residuals(4 * static_cast<int>(points->size()));
    mutable_parameter_block_sizes()->assign({3, 1});
  }
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    const double* n = x[0];
    double* jn = jacobians != nullptr ? jacobians[0] : nullptr;  // 4m x 3
    double* jd = jacobians != nullptr ? jacobians[1] : nullptr;  // 4m x 1
    const bool jac = jn != nullptr || jd != nullptr;
    for (std::size_t i = 0; i < points_->size(); ++i) {
      const FitPoint& q = (*points_)[i];
      const Eigen::Vector3d& p = q.p;
      const double s = q.inv_sd;
      double* r = residuals + 4 * i;
      r[0] = (n[0] * p.x() + n[1] * p.y() + n[2] * p.z() + x[1][0]) * s;
      for (int c = 0; c < 3; ++c) r[1 + c] = (n[c] - q.n[c]) * inv_sn_;
      double j[16] = {p.x() * s, p.y() * s, p.z() * s, s, inv_sn_, 0, 0, 0,
                      0,         inv_sn_,   0,         0, 0,       0, inv_sn_, 0};
      ApplyRobustScale<4>(loss_, r, jac ? j : nullptr);
      if (!jac) continue;
      for (int k = 0; k < 4; ++k) {
        if (jn != nullptr)
          for (int c = 0; c < 3; ++c) jn[(4 * i + k) * 3 + c] = j[k * 4 + c];
        if (jd != nullptr) jd[4 * i + k] = j[k * 4 + 3];
      }
    }
    return true;
  }

 private:
  const std::vector<FitPoint>* points_;
  double inv_sn_;
  RobustLoss loss_;
};

// Height h and its gradient at local (x, y) for coefficients c.
template <typename T>
void Height(const T* c, double x, double y, T* h, T* hx, T* hy) {
  *h = c[0] * (x * x) + c[1] * (x * y) + c[2] * (y * y) + c[3] * x + c[4] * y + c[5];
  *hx = c[0] * (2.0 * x) + c[1] * y + c[3];
  *hy = c[1] * x + c[2] * (2.0 * y) + c[4];
}

// Quadric residuals (r_d, r_n) of a point in local coordinates.
template <typename T>
void QuadricResiduals(const FitPoint& q, double inv_sn, const T* c, T* r) {
  T h, hx, hy;
  Height(c, q.p.x(), q.p.y(), &h, &hx, &hy);
  const T inv = 1.0 / ceres::sqrt(1.0 + hx * hx + hy * hy);
  r[0] = (q.p.z() - h) * inv * q.inv_sd;
  r[1] = (-hx * inv - q.n.x()) * inv_sn;
  r[2] = (-hy * inv - q.n.y()) * inv_sn;
  r[3] = (inv - q.n.z()) * inv_sn;
}

// The quadric c0..c5 against every sample point (local coordinates),
// robustly scaled; each point's Jacobian by forward-mode automatic
// differentiation (ceres::Jet).
class QuadricSampleCost final : public ceres::CostFunction {
 public:
  QuadricSampleCost(const std::vector<FitPoint>* local, double inv_sn, RobustLoss loss)
      : local_(local), inv_sn_(inv_sn), loss_(loss) {
    set_num_residuals(4 * static_cast<int>(local->size()));
    mutable_parameter_block_sizes()->assign({6});
  }
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    using Jet = ceres::Jet<double, 6>;
    const bool jac = jacobians != nullptr && jacobians[0] != nullptr;
    Jet c[6];
    for (int k = 0; k < 6; ++k) c[k] = Jet(x[0][k], k);
    for (std::size_t i = 0; i < local_->size(); ++i) {
      double* r = residuals + 4 * i;
      if (!jac) {
        QuadricResiduals(local_->at(i), inv_sn_, x[0], r);
        ApplyRobustScale<6>(loss_, r, nullptr);
        continue;
      }
      Jet rj[4];
      QuadricResiduals(local_->at(i), inv_sn_, c, rj);
      double* j = jacobians[0] + 24 * i;
      for (int k = 0; k < 4; ++k) {
        r[k] = rj[k].a;
        for (int m = 0; m < 6; ++m) j[k * 6 + m] = rj[k].v[m];
      }
      ApplyRobustScale<6>(loss_, r, j);
    }
    return true;
  }

 private:
  const std::vector<FitPoint>* local_;
  double inv_sn_;
  RobustLoss loss_;
};

double Rho(RobustLoss loss, double s) {
  if (loss == RobustLoss::kCauchy) return std::log1p(s);
  return s <= 1.0 ? s : 2.0 * std::sqrt(s) - 1.0;
}


}  // namespace

const char* SurfaceKindName(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::kNone: return "none";
    case SurfaceKind::kPlane: return "plane";
    case SurfaceKind::kQuadric: return "quadric";
  }
  return "unknown";
}

const char* FitOutcomeName(FitOutcome outcome) {
  switch (outcome) {
    case FitOutcome::kOk: return "ok";
    case FitOutcome::kNoConvergence: return "no convergence";
    case FitOutcome::kFailed: return "solver failure";
  }
  return "unknown";
}

void SurfaceModel::Evaluate(const Eigen::Vector3f& p, float* distance_m,
                            Eigen::Vector3f* normal_out) const {
  if (kind != SurfaceKind::kQuadric) {
    *distance_m = kind == SurfaceKind::kNone
                      ? 0.0f
                      : static_cast<float>(normal.dot(p.cast<double>()) + offset);
    *normal_out = normal.cast<float>();
    return;
  }
  const Eigen::Vector3d q = axes.transpose() * (p.cast<double>() - origin);
  double h, hx, hy;
  Height(quadric.data(), q.x(), q.y(), &h, &hx, &hy);
  const double inv = 1.0 / std::sqrt(1.0 + hx * hx + hy * hy);
  *distance_m = static_cast<float>((q.z() - h) * inv);
  *normal_out = (axes * Eigen::Vector3d(-hx * inv, -hy * inv, inv)).cast<float>();
}

float RobustRho(RobustLoss loss, float s) {
  if (loss == RobustLoss::kCauchy) return std::log1p(s);
  return s <= 1.0f ? s : 2.0f * std::sqrt(s) - 1.0f;
}

float ScaledSquaredResidual(const SurfaceModel& model, const Eigen::Vector3f& p,
                            const Eigen::Vector3f& n, float inv_sd,
                            const CeresRefinementOptions& o) {
  float d;
  Eigen::Vector3f nk;
  model.Evaluate(p, &d, &nk);
  const float rd = d * inv_sd;
  const float rn2 = (nk - n).squaredNorm() / (o.normal_scale_rad * o.normal_scale_rad);
  return rd * rd + rn2;
}

float GeometricCost(const SurfaceModel& model, const Eigen::Vector3f& p,
                    const Eigen::Vector3f& n, float inv_sd,
                    const CeresRefinementOptions& o) {
  return RobustRho(o.loss, ScaledSquaredResidual(model, p, n, inv_sd, o));
}

struct SurfaceFitter::Impl {
  CeresRefinementOptions options;
  std::vector<FitPoint> points, local;
  double n[3] = {0, 0, 1};
  double offset = 0.0;
  std::array<double, 6> c{};
  ceres::Problem plane;
  std::unique_ptr<ceres::Problem> quadric;  // built on first use
  ceres::Solver::Options solver;

  Impl(const CeresRefinementOptions& o, int m) : options(o), points(m), local(m) {
    const double inv_sn = 1.0 / o.normal_scale_rad;
    plane.AddParameterBlock(n, 3, new ceres::SphereManifold<3>());
    plane.AddParameterBlock(&offset, 1);
    plane.AddResidualBlock(new PlaneSampleCost(&points, inv_sn, o.loss), nullptr, n, &offset);
    // One residual block of 4m rows and 3 or 6 columns: the normal
    // equations (a 6 x 6 Cholesky) cost a fraction of a 192 x 6 QR, and the
    // columns are already of comparable scale (no Jacobi scaling needed:
    // LM's damping uses diag(J^T J) either way).
    solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    solver.jacobi_scaling = false;
    solver.max_num_iterations = o.max_solver_iterations;
    solver.num_threads = 1;
    solver.logging_type = ceres::SILENT;
    // Stop when an iteration lowers the robust cost by < 0.1 %: the robust
    // fit converges linearly and the last 0.1 % moves a plane by far less
    // than the noise the inlier rule tolerates (osd-learn: BR 3D 0.944 at
    // 1e-4 vs 0.943, half the iterations; paper/method_notes.md). Parameters
    // to ~1e-6 (1e-6 rad, microns).
    solver.function_tolerance = 1e-3;
    solver.parameter_tolerance = 1e-6;
  }

  void BuildQuadricProblem() {
    quadric = std::make_unique<ceres::Problem>();
    quadric->AddResidualBlock(
        new QuadricSampleCost(&local, 1.0 / options.normal_scale_rad, options.loss), nullptr,
        c.data());
  }

  Eigen::Vector3d Centroid() const {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (const FitPoint& p : points) s += p.p;
    return s / static_cast<double>(points.size());
  }
  Eigen::Matrix3d Covariance(const Eigen::Vector3d& centroid) const {
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const FitPoint& p : points) cov += (p.p - centroid) * (p.p - centroid).transpose();
    return cov;
  }

  // Sum of rho and RMS of r_d of the sample against the current plane.
  void PlaneCost(double* cost, double* rms) const {
    const Eigen::Vector3d nv(n[0], n[1], n[2]);
    const double inv_sn2 = 1.0 / (options.normal_scale_rad * options.normal_scale_rad);
    *cost = 0.0;
    double sq = 0.0;
    for (const FitPoint& p : points) {
      const double rd = (nv.dot(p.p) + offset) * p.inv_sd;
      *cost += Rho(options.loss, rd * rd + (nv - p.n).squaredNorm() * inv_sn2);
      sq += rd * rd;
    }
    *rms = std::sqrt(sq / static_cast<double>(points.size()));
  }

  bool TryQuadric(const Eigen::Vector3d& centroid, SurfaceModel* result, FitReport* rep);
};

// The quadric over the fitted plane: frame, linear least-squares start,
// robust Ceres fit; kept by the selection rule (header of surfel_options.h).
bool SurfaceFitter::Impl::TryQuadric(const Eigen::Vector3d& centroid, SurfaceModel* result,
                                     FitReport* rep) {
  const Eigen::Vector3d nv(n[0], n[1], n[2]);
  const Eigen::Vector3d origin = centroid - (nv.dot(centroid) + offset) * nv;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Covariance(centroid));
  Eigen::Vector3d e1 = eig.eigenvectors().col(2);
  e1 -= e1.dot(nv) * nv;
  if (e1.norm() < 1e-9) e1 = nv.unitOrthogonal();
  e1.normalize();
  Eigen::Matrix3d axes;
  axes << e1, nv.cross(e1), nv;
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d q = axes.transpose() * (points[i].p - origin);
    local[i] = {q, axes.transpose() * points[i].n, points[i].inv_sd};
    Eigen::Matrix<double, 6, 1> a;
    a << q.x() * q.x(), q.x() * q.y(), q.y() * q.y(), q.x(), q.y(), 1.0;
    ata += a * a.transpose();
    atb += a * q.z();
  }
  ata.diagonal().array() += 1e-12;
  const Eigen::Matrix<double, 6, 1> start = ata.ldlt().solve(atb);
  if (!start.allFinite()) return false;
  for (int k = 0; k < 6; ++k) c[k] = start[k];
  if (!quadric) BuildQuadricProblem();
  ceres::Solver::Summary summary;
  ceres::Solve(solver, quadric.get(), &summary);
  rep->solver_iterations += static_cast<int>(summary.iterations.size());
  if (!summary.IsSolutionUsable()) return false;
  double cost = 0.0;
  quadric->Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  rep->quadric_cost = 2.0 * cost;  // Ceres reports 1/2 sum rho
  if (!(rep->quadric_cost <= (1.0 - options.quadric_min_gain) * rep->plane_cost)) return false;
  if (summary.termination_type == ceres::NO_CONVERGENCE) rep->outcome = FitOutcome::kNoConvergence;
  result->kind = SurfaceKind::kQuadric;
  result->origin = origin;
  result->axes = axes;
  result->quadric = c;
  return true;
}

SurfaceFitter::SurfaceFitter(const CeresRefinementOptions& options, int num_points)
    : impl_(std::make_unique<Impl>(options, num_points)) {}
SurfaceFitter::~SurfaceFitter() = default;
int SurfaceFitter::num_points() const { return static_cast<int>(impl_->points.size()); }
std::vector<FitPoint>& SurfaceFitter::points() { return impl_->points; }

FitReport SurfaceFitter::Fit(SurfaceModel* model) {
  Impl& f = *impl_;
  FitReport rep;
  rep.kind = model->kind;
  const Eigen::Vector3d centroid = f.Centroid();
  Eigen::Vector3d nv = model->normal;
  double offset = model->offset;
  if (model->kind == SurfaceKind::kNone) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(f.Covariance(centroid));
    nv = eig.eigenvectors().col(0);
    offset = -nv.dot(centroid);
  }
  if (nv.dot(centroid) > 0) nv = -nv, offset = -offset;  // face the camera
  for (int k = 0; k < 3; ++k) f.n[k] = nv[k];
  f.offset = offset;
  ceres::Solver::Summary summary;
  ceres::Solve(f.solver, &f.plane, &summary);
  rep.solver_iterations = static_cast<int>(summary.iterations.size());
  nv = Eigen::Vector3d(f.n[0], f.n[1], f.n[2]);
  if (!summary.IsSolutionUsable() || !nv.allFinite() || !std::isfinite(f.offset) ||
      nv.norm() < 0.5) {
    rep.outcome = FitOutcome::kFailed;
    return rep;
  }
  if (summary.termination_type == ceres::NO_CONVERGENCE) rep.outcome = FitOutcome::kNoConvergence;
  nv.normalize();
  if (nv.dot(centroid) > 0) nv = -nv, f.offset = -f.offset;
  for (int k = 0; k < 3; ++k) f.n[k] = nv[k];
  f.PlaneCost(&rep.plane_cost, &rep.plane_rms_scaled);
  SurfaceModel result;
  result.kind = SurfaceKind::kPlane;
  result.normal = nv;
  result.offset = f.offset;
  if (rep.plane_rms_scaled > f.options.quadric_rms_trigger) f.TryQuadric(centroid, &result, &rep);
  rep.kind = result.kind;
  *model = result;
  return rep;
}

}  // namespace sg

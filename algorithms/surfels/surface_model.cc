#include "algorithms/surfels/surface_model.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <ceres/ceres.h>

namespace sg {
namespace {

// One point's residuals (r_d, r_n) against the plane (n, offset):
// r_d = (n . p + offset) / s_d, r_n = (n - n_i) / s_n. Analytic Jacobians:
// d r_d / d n = p / s_d, d r_d / d offset = 1 / s_d, d r_n / d n = I / s_n.
class PlanePointCost final : public ceres::SizedCostFunction<4, 3, 1> {
 public:
  PlanePointCost(const FitPoint* point, double inv_sn) : point_(point), inv_sn_(inv_sn) {}
  bool Evaluate(double const* const* x, double* r, double** jacobians) const override {
    const Eigen::Vector3d& p = point_->p;
    const double s = point_->inv_sd;
    const double* n = x[0];
    r[0] = (n[0] * p.x() + n[1] * p.y() + n[2] * p.z() + x[1][0]) * s;
    for (int c = 0; c < 3; ++c) r[1 + c] = (n[c] - point_->n[c]) * inv_sn_;
    if (jacobians != nullptr) {
      if (jacobians[0] != nullptr) {  // 4 x 3, row-major
        double* j = jacobians[0];
        for (int c = 0; c < 3; ++c) j[c] = p[c] * s;
        for (int k = 3; k < 12; ++k) j[k] = 0.0;
        j[3] = j[7] = j[11] = inv_sn_;
      }
      if (jacobians[1] != nullptr) {
        jacobians[1][0] = s;
        jacobians[1][1] = jacobians[1][2] = jacobians[1][3] = 0.0;
      }
    }
    return true;
  }

 private:
  const FitPoint* point_;
  double inv_sn_;
};

// Height h and its gradient at local (x, y) for coefficients c.
template <typename T>
void Height(const T* c, double x, double y, T* h, T* hx, T* hy) {
  *h = c[0] * (x * x) + c[1] * (x * y) + c[2] * (y * y) + c[3] * x + c[4] * y + c[5];
  *hx = c[0] * (2.0 * x) + c[1] * y + c[3];
  *hy = c[1] * x + c[2] * (2.0 * y) + c[4];
}

// Quadric residuals (r_d, r_n) of a point in local coordinates (automatic
// derivatives).
struct QuadricPointCost {
  const FitPoint* q;
  double inv_sn;
  template <typename T>
  bool operator()(const T* c, T* r) const {
    T h, hx, hy;
    Height(c, q->p.x(), q->p.y(), &h, &hx, &hy);
    const T inv = 1.0 / ceres::sqrt(1.0 + hx * hx + hy * hy);
    r[0] = (q->p.z() - h) * inv * q->inv_sd;
    r[1] = (-hx * inv - q->n.x()) * inv_sn;
    r[2] = (-hy * inv - q->n.y()) * inv_sn;
    r[3] = (inv - q->n.z()) * inv_sn;
    return true;
  }
};

double Rho(RobustLoss loss, double s) {
  if (loss == RobustLoss::kCauchy) return std::log1p(s);
  return s <= 1.0 ? s : 2.0 * std::sqrt(s) - 1.0;
}

ceres::Problem::Options ProblemOptions() {
  ceres::Problem::Options o;
  o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // one shared loss
  return o;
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
  std::unique_ptr<ceres::LossFunction> loss;
  double n[3] = {0, 0, 1};
  double offset = 0.0;
  std::array<double, 6> c{};
  ceres::Problem plane{ProblemOptions()};
  std::unique_ptr<ceres::Problem> quadric;  // built on first use
  ceres::Solver::Options solver;

  Impl(const CeresRefinementOptions& o, int m) : options(o), points(m), local(m) {
    if (o.loss == RobustLoss::kCauchy) loss = std::make_unique<ceres::CauchyLoss>(1.0);
    else loss = std::make_unique<ceres::HuberLoss>(1.0);
    const double inv_sn = 1.0 / o.normal_scale_rad;
    plane.AddParameterBlock(n, 3, new ceres::SphereManifold<3>());
    plane.AddParameterBlock(&offset, 1);
    for (const FitPoint& p : points) {
      plane.AddResidualBlock(new PlanePointCost(&p, inv_sn), loss.get(), n, &offset);
    }
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = o.max_solver_iterations;
    solver.num_threads = 1;
    solver.logging_type = ceres::SILENT;
    // Relative tolerances well below what matters here (a 1e-4 change of a
    // robust cost; parameters to ~1e-6, i.e. 1e-6 rad and microns).
    solver.function_tolerance = 1e-4;
    solver.parameter_tolerance = 1e-6;
  }

  void BuildQuadricProblem() {
    quadric = std::make_unique<ceres::Problem>(ProblemOptions());
    const double inv_sn = 1.0 / options.normal_scale_rad;
    for (const FitPoint& q : local) {
      quadric->AddResidualBlock(
          new ceres::AutoDiffCostFunction<QuadricPointCost, 4, 6>(new QuadricPointCost{&q, inv_sn}),
          loss.get(), c.data());
    }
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

// Options of the surfel stage (Sec. 3.1): initial segmentation by the
// comparator of Eq. 1-2 and two-pass labelling, then refinement of the
// boundaries (Eq. 5-8). Defaults are the paper's values where it gives them
// (50 bins, delta_adj = 5 mm); the others are this implementation's choices,
// documented in paper/method_notes.md ("Sec. 3.1 Surfels").
#pragma once

#include <cstdint>
#include <string>

#include "algorithms/normals/organized_normals.h"

namespace sg {

// Which refiner runs after the initial segmentation: none, the paper's
// annealing, or the Ceres surface-fit refiner (ceres_refiner.h, a variant).
enum class RefinementMethod { kNone, kAnnealing, kCeres };
// kImprovementOnly: the paper's rule, S_new is kept only if C(S) increases.
// kMetropolis: also keep a decrease dC with probability exp(dC / T_t).
enum class AcceptanceRule { kImprovementOnly, kMetropolis };

// Robust loss rho(s) of the Ceres refiner, on a squared scaled residual s:
// Cauchy rho = log(1 + s); Huber rho = s for s <= 1, else 2 sqrt(s) - 1
// (Ceres' CauchyLoss(1) and HuberLoss(1)).
enum class RobustLoss { kCauchy, kHuber };

const char* RefinementMethodName(RefinementMethod m);
const char* AcceptanceRuleName(AcceptanceRule r);
const char* RobustLossName(RobustLoss l);
// Parses "none" / "annealing" / "ceres" (and "improvement" / "metropolis",
// "cauchy" / "huber").
bool ParseRefinementMethod(const std::string& s, RefinementMethod* m);
bool ParseAcceptanceRule(const std::string& s, AcceptanceRule* r);
bool ParseRobustLoss(const std::string& s, RobustLoss* l);

// Eq. 2: D_c = sqrt(dp^2 + dbeta^2 + dgamma^2), each term divided by its
// local scale ("normalised within the local neighbourhood"):
//   dp     = |p_i - p_j| / (d_px * z_i / fx + depth_step_per_m2 * z_i^2),
//            the spacing of adjacent pixels of a fronto-parallel surface at
//            that depth plus the sensor's depth step there;
//   dbeta  = |beta_i - beta_j| / beta_scale_rad;
//   dgamma = |gamma_i - gamma_j| / gamma_scale_rad.
struct ComparatorOptions {
  // delta_Dc of Eq. 1 (unitless): neighbours with D_c below it share a label.
  float threshold = 1.5f;
  // Kinect v1 disparity quantisation: depth step ~ 2.85e-3 * z^2 (1/m).
  float depth_step_per_m2 = 2.85e-3f;
  float beta_scale_rad = 0.03f;   // scale of beta differences (Eq. 3)
  float gamma_scale_rad = 0.03f;  // scale of gamma differences (Eq. 4)

  bool IsValid(std::string* why) const;
};

// The Ceres refiner (not in the paper; paper/method_notes.md, "Ceres
// refinement"). Each surfel carries a plane, or a quadric height field where
// the plane fits poorly, fit robustly to a sample of its points; boundary
// points move to the candidate surfel of least combined cost
//   E_k(p) = rho(d_k(p)^2 / s_d^2 + |n_k(p) - n_p|^2 / s_n^2)
//            + colour_weight * rho(zeta^2(p, s_k))            (zeta: Eq. 8)
// and the surfaces are refit, round by round. The candidates, delta_adj and
// zeta's scales are RefinementOptions' (adjacency_m, lab_scale,
// beta_scale_rad).
struct CeresRefinementOptions {
  // N_max: rounds of reassignment + refit after the initial fit. 2, not 5:
  // on osd-learn rounds 3-5 add 0.3 points of 3D boundary recall (0.9400 ->
  // 0.9430; none 0.9325) and 0.3 of object recall, and on the frames where
  // they run (fronts between near-coplanar surfels of one table;
  // method_notes, "Ceres refinement") they cost half the refinement's time.
  int max_rounds = 2;
  // Stop when the total cost E changes by less than epsilon * E (relative),
  // or when a round moves fewer than min_moved_fraction of the boundary
  // points (all live boundary points at the round's start).
  double epsilon = 1e-3;
  double min_moved_fraction = 0.005;
  // A boundary moves at most this many pixels per round (the reassignment
  // front advances from the boundary breadth-first, one pixel per step).
  int max_shift_px = 4;
  // Rounds after the first start only from the boundary points the last
  // round may have changed the decision of: within sigma / 2 pixels of a
  // point it moved, or with a surfel refit after it in their sigma x sigma
  // patch (false: from the whole boundary, every round).
  bool restrict_later_rounds = true;
  // Points per surfel fit (a deterministic stride sample of its points;
  // 48 before session 4, 32 measured as good on osd-learn at 2/3 the cost).
  int max_fit_points = 32;
  // A surfel is refit when at least this fraction of its points changed
  // since its last fit (0: after any change); otherwise its surface stays.
  float refit_min_changed_fraction = 0.01f;
  // A surfel with fewer points is not fit ("too few points", reported) and
  // is frozen: its points stay and no point moves into it.
  int min_fit_points = 12;
  // Levenberg-Marquardt iterations per fit; hitting it is reported as
  // "no convergence" (the last iterate is kept when Ceres deems it usable).
  int max_solver_iterations = 25;
  RobustLoss loss = RobustLoss::kCauchy;
  // s_d(z) = distance_scale_m * max(z^2, 0.25 m^2) / 1 m^2: Kinect v1 axial
  // noise grows with z^2 (about 1.5 mm at 1 m).
  float distance_scale_m = 0.0015f;
  float normal_scale_rad = 0.15f;  // s_n (|n_k - n_p| ~ angle in radians)
  float colour_weight = 1.0f;      // weight of the Eq. 8 term
  // A point moves only to a surfel whose surface it fits: scaled geometric
  // residual sqrt(r_d^2 + |r_n|^2) <= inlier_residual (noise scales s_d,
  // s_n). Keeps points of a face the initial surfel wrongly spans (a box
  // side sliver in its top's surfel) from being pushed to a surface they
  // do not lie on either (paper/method_notes.md, "Ceres refinement").
  float inlier_residual = 3.0f;
  // Model selection: a quadric is tried when the plane's RMS point-to-plane
  // distance on the sample exceeds quadric_rms_trigger * s_d, and kept when
  // its robust cost is at most (1 - quadric_min_gain) times the plane's.
  float quadric_rms_trigger = 1.5f;
  float quadric_min_gain = 0.25f;

  bool IsValid(std::string* why) const;
};

struct RefinementOptions {
  RefinementMethod method = RefinementMethod::kAnnealing;
  AcceptanceRule acceptance = AcceptanceRule::kImprovementOnly;
  // Variant (not in the paper): judge the proposed moves between each pair
  // of surfels as one block and keep only the blocks that raise C; S_new is
  // then judged as usual. The paper (false) judges all moves at once, which
  // on real frames often rejects the first S_new because a few bad blocks
  // outweigh many good ones.
  bool pairwise_blocks = false;
  int num_bins = 50;  // n_b of Eq. 7, for Phi, Psi (0..180 deg), Omega (-pi..pi)
  // Termination (Sec. 3.1): |C(S_new) - C(S_old)| < epsilon, or N_max
  // iterations. The paper gives no values; Fig. 2 shows 5 iterations.
  double epsilon = 1e-4;
  int max_iterations = 10;
  // delta_adj (m): a surfel is a candidate for a boundary point when one of
  // its points in the sigma x sigma patch is closer than this in 3D. It is
  // raised to the comparator's local point spacing where that is larger, so
  // far, slanted surfaces keep their neighbours.
  float adjacency_m = 0.005f;
  // Eq. 8 zeta = sqrt((|c_p - c_k| / lab_scale)^2 + (|b_p - b_k| / beta_scale)^2).
  float lab_scale = 10.0f;        // CIE Lab units (Delta E 1976)
  float beta_scale_rad = 0.1f;    // radians
  // Metropolis only: T_t = initial_temperature * cooling^t (units of C), and
  // each boundary point is proposed with probability proposal_fraction.
  double initial_temperature = 1e-3;
  double cooling = 0.85;
  double proposal_fraction = 0.5;
  std::uint64_t seed = 1;
  // phi, psi, alpha (Eq. 5) are measured against a reference centroid and
  // mean normal per surfel, frozen while points move; a surfel's reference
  // (and its histograms) is rebuilt when its live centroid moved more than
  // reference_refresh_m or its mean normal turned more than
  // reference_refresh_rad since the reference was taken.
  float reference_refresh_m = 0.005f;
  float reference_refresh_rad = 0.035f;
  CeresRefinementOptions ceres;  // method = kCeres only

  bool IsValid(std::string* why) const;
};

// Splitting of two-pass segments that hold two surfaces (not in the paper;
// paper/method_notes.md, "Normal-mode split"). One leaking pixel pair is
// enough for the two-pass union-find to join two surfaces, e.g. the top of a
// stacked box and the top of the box below it through the smoothed normals
// of the crease between them; no later stage can undo it (grouping only
// merges surfels). A segment is split when its normals form two modes:
// 2-means on the unit normals gives two mean directions at least
// min_angle_rad apart, few normals lie between them (the middle third of the
// arc holds at most max_valley_fraction of the pixels: a crease, not a
// curved surface such as a cylinder), and the pixels of each mode,
// connected in the image and adjacent in 3D, form at least two pieces of
// min_piece_px pixels. Every piece gets its own label (smaller ones become
// fragments); large pieces are tested again, up to max_depth levels.
struct NormalSplitOptions {
  bool enabled = false;                   // false: the paper (no split)
  float min_angle_rad = 0.5235988f;       // 30 deg between the two modes
  float max_valley_fraction = 0.15f;      // of the segment's pixels
  int min_piece_px = 200;                 // pixels of a piece that counts
  int max_depth = 3;                      // recursion levels
  // Wide creases (session 5; off: the valley bound alone). A segment whose
  // modes are at least wide_crease_min_angle_rad apart is split with the
  // looser valley bound wide_crease_max_valley_fraction. Box faces meet at
  // ~90 deg, and a segment over a stacked box can hold two smoothed creases
  // (OSD learn22: modes 83 deg apart, valley 0.16); the two modes of a
  // convex curved surface lie about half its visible arc apart (the
  // cylinder segments of osd-learn with valley 0.15-0.2: 36-62 deg), so
  // the looser bound does not cut them. Chosen on osd-learn.
  bool wide_crease = false;
  float wide_crease_min_angle_rad = 1.2217305f;  // 70 deg
  float wide_crease_max_valley_fraction = 0.2f;  // of the segment's pixels

  bool IsValid(std::string* why) const;
};

struct SurfelOptions {
  NormalOptions normals;
  // sigma (pixels, odd): side of the square neighbourhood Omega of Eq. 3
  // (beta over the sigma x sigma window, centre excluded) and of the patch
  // of Eq. 8. The paper gives no value.
  int sigma_px = 5;
  ComparatorOptions comparator;
  // A segment of the two-pass labelling with fewer core pixels (pixels whose
  // whole sigma x sigma patch carries its label) is a fragment: specks and
  // strips narrower than sigma, such as the bands along creases.
  // Its pixels are re-assigned by the zeta rule of Eq. 8 to adjacent surfels
  // (wave by wave from the surviving surfels); pixels no surfel reaches stay 0.
  int min_surfel_core_px = 30;
  // Split two-pass segments with two normal modes before the fragments.
  NormalSplitOptions normal_split;
  RefinementOptions refinement;

  bool IsValid(std::string* why) const;
};

}  // namespace sg

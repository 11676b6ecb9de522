// The convexity test of Sec. 3.2 / Fig. 4A-D between two adjacent surfels
// s_k and s_j. A line joins the point of s_k farthest above/below the plane
// of s_j with the point of s_j farthest above/below the plane of s_k; d_p is
// the signed distance of the line's midpoint from each plane (normals towards
// the camera, so positive = above the surface). The pair is convex when
// d_p < 0 for both planes, for all N lines (N = 5 in the paper).
//
// Which N lines (the paper leaves it open; paper/method_notes.md, "Sec. 3.2
// Grouping"): the shared boundary is cut into N equal sections along its
// main direction, and line i joins the farthest points of s_k and s_j whose
// projections on that direction fall in section i. So the N lines cross the
// boundary at N places, and a protrusion anywhere along it is seen.
//
// The planes are fitted per section too (see section_planes).
//
// Noise: a tolerance tau (metres) makes near-zero d_p "flat" instead of
// random, and the farthest point of a section skips a small fraction of the
// most extreme points (flying pixels, depth outliers).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "algorithms/grouping/surfel_stats.h"

namespace sg {

struct ConvexityOptions {
  // N: lines tested per adjacent pair; all must be convex to merge (paper: 5).
  int num_lines = 5;
  // tau, metres: a line is concave when d_p > tau for either plane, convex
  // when d_p < tau for both and d_p < -tau for at least one, flat when
  // |d_p| <= tau for both. The paper's test is tau = 0; 4 mm is about twice
  // the Kinect depth noise at 1 m, so a pair of co-planar surfels is flat
  // rather than randomly convex or concave. Steps higher than 2 tau are seen.
  float tolerance_m = 0.004f;
  // Fraction of the most distant points of each section skipped before the
  // farthest is taken (0 = the paper's strict maximum).
  float outlier_fraction = 0.02f;
  // Shared boundaries shorter than this along their main direction are not
  // cut into sections: one line joins the surfels' overall farthest points.
  float min_section_length_m = 0.01f;
  // Measure d_p against each surfel's plane fitted within the section (its
  // tangent plane near the line) instead of the plane of the whole surfel.
  // Equal for flat surfels; for curved ones (a cylinder's side) the global
  // plane is a chord plane that the surfel's own neighbourhood lies above,
  // which makes e.g. a partly hidden lid look concave. false = the paper's
  // literal whole-surfel planes.
  bool section_planes = true;
  // Section planes are fitted only in sections at least this wide along the
  // boundary (its length / num_lines); narrower sections are thin slabs
  // whose points lie near one line, so their plane is undetermined and they
  // keep the surfel's own plane. 0 = always fit (session 2 behaviour).
  float min_section_plane_width_m = 0.01f;
  // The paper checks "a set of 5 lines" and merges when all are convex: a
  // pair for which fewer than num_lines lines can be built (a shared
  // boundary shorter than min_section_length_m, or sections without points
  // of one surfel) is undetermined, i.e. cut. false: any line suffices (one
  // line joining the overall farthest points on short boundaries).
  bool require_all_lines = true;
  // Direction along which the shared boundary is cut into the num_lines
  // sections. Two surfels that meet along an edge share it on both their
  // planes, so when the planes are at least min_crease_angle_rad apart the
  // sections run along the planes' intersection line (the crease) and the
  // contacts' extent along it is the boundary's length. Below that angle
  // (co-planar pieces, a gentle bend), and with crease_sections = false
  // (session 3), the principal axis of the contact points is used: when two
  // faces touch only at a corner (learn22: a side of the upper box and the
  // front of the box below, 37 contact pixels spread along the lower box's
  // top edge), that axis runs across both planes and the sections become
  // slabs at the contact that miss the surfels' far parts.
  bool crease_sections = true;
  float min_crease_angle_rad = 0.34906584f;  // 20 deg
  // Curved surfels: the planes as tangent planes at the shared boundary
  // (a reading of "the s_j plane" for curved surfels; off by default, on in
  // Table 2's surfelgrasp-variant row). A smooth concave surface cut into
  // several surfels (the inside of a bowl or pot) is concave between every
  // two of its pieces when the planes are the surfels' chord planes: the
  // farthest points lie centimetres above them (d_p 29-55 mm on osd-learn's
  // bowls). With tangent_planes, a pair the whole-surfel test calls concave
  // is re-tested in each section with only the points within tangent_band_m
  // (3D) of that section's contacts: their planes are the surfels' tangent
  // planes near the line and the line joins the farthest band points. The
  // pair merges (as a flat pair, not a convex relation) when more than half
  // of the sections give such a line and in every one of them the two band
  // planes are within max_tangent_angle_rad (no crease: the surface goes on
  // smoothly) and d_p <= tangent_tolerance_m for both. Over a band of width
  // w a surface of radius r folds by ~w / r, a crease by its full angle: the
  // concave creases between objects on osd-learn (box on table, box on box,
  // pot wall on its bottom) are 60-95 deg and stay cut.
  bool tangent_planes = false;
  float tangent_band_m = 0.015f;              // w, metres
  float max_tangent_angle_rad = 0.78539816f;  // 45 deg
  // d_p bound of the band lines, metres: 2 tau, as the band planes are
  // fitted to strips of ~1.5 cm whose tilt the depth noise moves by a few
  // degrees (measured on osd-learn; with tau the bowls' band lines are
  // 4-9 mm).
  float tangent_tolerance_m = 0.008f;

  bool IsValid(std::string* why) const;
};

enum class ShapeRelation {
  kConvex,        // all lines below both planes (same object, Fig. 4A-B)
  kFlat,          // all lines within tau of both planes (co-planar pair)
  kConcave,       // some line above a plane (a protrusion, Fig. 4C-D)
  kUndetermined,  // no line could be built (a surfel without points/plane)
};
const char* ShapeRelationName(ShapeRelation relation);

struct ConvexityResult {
  ShapeRelation relation = ShapeRelation::kUndetermined;
  int lines_tested = 0;
  // Largest midpoint distance d_p over all lines and both planes, metres
  // (of the whole-surfel test).
  float max_dp_m = 0.0f;
  // tangent_planes: the whole-surfel test said concave, the tangent-plane
  // test in the bands along the boundary found a smooth continuation
  // (relation is then kFlat).
  bool smooth_continuation = false;
};

// Tests s_k against s_j. `contact_points_m` are the 3D points of the shared
// boundary (AdjacencyEdge::contact_pixels); when fewer than 2, the boundary
// direction is the planes' intersection line. Symmetric in (k, j).
ConvexityResult TestConvexity(const SurfelGeometry& k, const SurfelGeometry& j,
                              std::span<const Eigen::Vector3f> contact_points_m,
                              const ConvexityOptions& options);

}  // namespace sg

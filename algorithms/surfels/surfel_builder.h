// Surfel records (results.h) from a surfel partition: pixels, boundary,
// centroid, mean normal, least-squares plane, mean Lab and mean beta.
#pragma once

#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "algorithms/core/results.h"
#include "algorithms/normals/organized_normals.h"
#include "algorithms/surfels/point_features.h"

namespace sg {

// Whether pixel (u, v), labelled l = labels.at(u, v), is a boundary pixel of
// its segment: the meaning of Surfel::boundary wherever surfels are made
// (BuildSurfels, ComputeSurfelStats, MergeObjectSurfels). It is one when the
// pixel lies on the frame border or has a 4-neighbour with another label
// (another surfel or an unlabeled pixel), i.e. it is not interior.
inline bool IsSurfelBoundaryPixel(const LabelImage& labels, int u, int v) {
  if (u == 0 || v == 0 || u + 1 >= labels.width() || v + 1 >= labels.height())
    return true;
  const Label l = labels.at(u, v);
  return labels.at(u - 1, v) != l || labels.at(u + 1, v) != l ||
         labels.at(u, v - 1) != l || labels.at(u, v + 1) != l;
}

// One Surfel per label 1..labels.MaxLabel() that has pixels, in label order.
// A boundary pixel has a 4-neighbour outside its surfel (another surfel, an
// unlabeled pixel or the image border): IsSurfelBoundaryPixel. The plane is
// fitted to the surfel's points (smallest-eigenvalue direction of their
// covariance, oriented like the mean normal).
void BuildSurfels(const Frame& frame, const NormalImage& normals,
                  const PointFeatures& features, const LabelImage& labels,
                  std::vector<Surfel>* surfels);

}  // namespace sg

// Fixtures shared by the over-segmentation baselines' known-answer tests.
#pragma once

#include <map>
#include <set>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "datasets/synthetic/test_scenes.h"

namespace sg::baselines::testing {

// The test scenes' view at half resolution (320 x 240, focal length and
// principal point halved): the same scene with a quarter of the pixels, for
// the known-answer tests of the slow segmenters (quick shift).
inline synth::TestSceneOptions HalfResolution() {
  synth::TestSceneOptions o;
  o.width = 320;
  o.height = 240;
  o.intrinsics.fx_px *= 0.5f;
  o.intrinsics.fy_px *= 0.5f;
  o.intrinsics.cx_px = 159.5f;
  o.intrinsics.cy_px = 119.5f;
  return o;
}

// The box-on-table scene (valid geometry everywhere it is seen), repainted
// red left of column `edge_u` and blue from it on.
inline Frame TwoColourFrame(int edge_u = 320,
                            const synth::TestSceneOptions& options = {}) {
  Frame f = synth::MakeBoxOnTable(synth::BoxView::kFaceOn, options);
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      f.colors[static_cast<std::size_t>(v) * f.width + u] =
          u < edge_u ? Rgb8{200, 30, 30} : Rgb8{30, 30, 200};
    }
  }
  return f;
}

// Segments that have pixels on both sides of column edge_u.
inline int SegmentsStraddling(const LabelImage& labels, int edge_u) {
  std::map<Label, std::set<bool>> sides;
  for (int v = 0; v < labels.height(); ++v) {
    for (int u = 0; u < labels.width(); ++u) {
      const Label l = labels.at(u, v);
      if (l != kUnlabeled) sides[l].insert(u < edge_u);
    }
  }
  int straddling = 0;
  for (const auto& [l, s] : sides) straddling += s.size() > 1 ? 1 : 0;
  return straddling;
}

// The box-on-table scene painted one grey: only geometry separates the box.
inline Frame UniformGreyBoxFrame(const synth::TestSceneOptions& options = {}) {
  Frame f = synth::MakeBoxOnTable(synth::BoxView::kFaceOn, options);
  for (Rgb8& c : f.colors) c = Rgb8{128, 128, 128};
  return f;
}

// Fraction of the GT object `object` whose pixels carry the label that is
// most common on it, and that label.
inline Label MajorityLabel(const LabelImage& gt, const LabelImage& seg,
                           Label object) {
  std::map<Label, int> counts;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    if (gt[i] == object && seg[i] != kUnlabeled) ++counts[seg[i]];
  }
  Label best = kUnlabeled;
  int best_count = 0;
  for (const auto& [l, c] : counts) {
    if (c > best_count) best = l, best_count = c;
  }
  return best;
}

}  // namespace sg::baselines::testing

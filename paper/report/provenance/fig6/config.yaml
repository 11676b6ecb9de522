# Fig. 6 of Asif et al. (ECCV 2014): 3D boundary recall (left) and 3D
# under-segmentation error (right) against the number of segments on OSD,
# for the paper's surfels (initial = before refinement, refined = after the
# annealing refinement of Sec. 3.1) and the over-segmentation baselines
# GBH, SLIC, Quickshift (the paper's) and VCCS (Papon et al. 2013, where
# the 3D metrics come from), each swept over its segment-count parameter.
# The surfels' count is set by delta_Dc of Eq. 1 (surfels.comparator.
# threshold; on learn20: 1.0 -> 52, 1.25 -> 18, 1.5 -> 6, 2.5 -> 3 surfels;
# 2.0 also gives 3, a duplicate point), the
# baselines' by their own knob; tests/experiments/fig6_sweep_test.cc checks
# that every sweep moves its count monotonically on a real frame.
# The x-axis is the `segments` aggregate of each run, the y-axes the
# boundary_recall_3d / undersegmentation_3d aggregates (summary.csv).
# Ground truth: mOSD part level (every visible part its own region).
name: fig6
description: "Fig. 6: 3D boundary recall and 3D under-segmentation error vs. number of segments on OSD (mOSD learn, part level)"
datasets:
  - kind: osd
    root: osd-learn            # relative to data_root / --data-root / SG_DATA_ROOT
    split: learn
    level: part
    fallback: {count: 6}
methods:
  - name: surfelgrasp
    label: surfelgrasp-initial
    set: {refinement: none, run_grasping: false}
    sweep:
      surfels.comparator.threshold: [1.0, 1.25, 1.5, 2.5]
  - name: surfelgrasp
    label: surfelgrasp-refined
    set: {refinement: annealing, run_grasping: false}
    sweep:
      surfels.comparator.threshold: [1.0, 1.25, 1.5, 2.5]
  # The baselines' keys: <method>.<field>, experiments/baseline_option_fields.cc.
  - name: slic
    sweep:
      slic.region_size_px: [40, 28, 20, 14, 10]
  # Quickshift: num_segments cuts quick shift's full hierarchy (tau =
  # infinity) to exactly that many segments (baselines/quickshift_segmenter.h).
  - name: quickshift
    sweep:
      quickshift.num_segments: [200, 400, 800, 1600]
  # GBH: the FH hierarchy is merged level by level until num_segments remain
  # (baselines/gbh_segmenter.h).
  - name: gbh
    sweep:
      gbh.num_segments: [25, 50, 100, 200, 400, 800]
  - name: vccs
    sweep:
      vccs.seed_resolution_m: [0.08, 0.05, 0.035, 0.025, 0.018]
metrics: [boundary_recall, undersegmentation]
save: {labels: true, grasps: false}

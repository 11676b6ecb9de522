# Ablation of the grouping criteria of Sec. 3.2: the co-planarity merge
# (CGAL plane fits) on (the paper) and off (convexity only), and the
# normal-mode split of two-pass segments (not in the paper; off by default),
# and the tangent-plane reading of the convexity test for curved surfels
# (grouping.convexity.tangent_planes, off by default), and the container
# rims (grouping.container.enabled, off by default; alone on the paper's
# method, and on top of Table 2's variant), scored by OSD object precision /
# recall at both levels.
name: ablation_grouping
description: "Ablation: grouping with and without the co-planarity criterion on OSD (mOSD learn)"
datasets:
  - kind: osd
    root: osd-learn
    split: learn
    level: part
    fallback: {count: 6}
methods:
  - name: surfelgrasp
    set: {run_grasping: false}
    sweep:
      grouping.use_coplanarity: [true, false]
  - name: surfelgrasp
    label: surfelgrasp-normal-split
    set: {run_grasping: false, surfels.normal_split.enabled: true}
  - name: surfelgrasp
    label: surfelgrasp-tangent-planes
    set: {run_grasping: false}
    sweep:
      grouping.convexity.tangent_planes: [false, true]
  - name: surfelgrasp
    label: surfelgrasp-container-rims
    set: {run_grasping: false, grouping.container.enabled: true}
  - name: surfelgrasp
    label: surfelgrasp-variant-without-container-rims
    set: {run_grasping: false, surfels.normal_split.enabled: true, surfels.normal_split.wide_crease: true, grouping.coplanarity.occluded_parts: true, grouping.convexity.tangent_planes: true}
metrics: [osd_precision_recall]

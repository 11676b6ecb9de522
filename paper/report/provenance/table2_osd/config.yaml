# Table 2 of Asif et al. (ECCV 2014): object segmentation precision and
# recall on OSD (Richtsfeld et al. protocol: per GT object its best-
# overlapping segment, averaged over objects), beside the object
# segmentation baselines LCCP, CPC (Stein / Schoeler et al., PCL) and a
# table-top Euclidean clustering. Both GT levels are scored: part level
# (mOSD, model-free protocol) and object level (original OSD, label / 10);
# aggregate rows `over: objects` are the Table 2 numbers, `group:
# category:<name>` the per-category breakdown.
name: table2_osd
description: "Table 2: object precision / recall on OSD (mOSD learn; part and object level, per category)"
datasets:
  - kind: osd
    root: osd-learn
    split: learn
    level: part
    fallback: {count: 6}
# The baselines run with run_grasping false: these tables score segmentation
# only, and their grasp selection needs the paper's surfels (a frame where
# the surfels fail would fail the baseline too).
methods:
  - name: surfelgrasp
    set: {run_grasping: false}
  # Not in the paper: two-pass segments with two normal modes are cut before
  # the fragments (surfels.normal_split, method_notes "Grouping").
  - name: surfelgrasp
    label: surfelgrasp-normal-split
    set: {run_grasping: false, surfels.normal_split.enabled: true}
  # Not in the paper either: the split (with the looser valley bound for
  # modes >= 70 deg apart, surfels.normal_split.wide_crease, session 5)
  # plus co-planarity for the parts of an object split by an occluder
  # (grouping.coplanarity.occluded_parts, method_notes "Sec. 3.2 Grouping",
  # sessions 4-5), plus tangent planes for curved surfels in the convexity
  # test (grouping.convexity.tangent_planes: pieces of a bowl's or pot's
  # inside join, session 6), plus container rims (grouping.container.enabled:
  # the inside of a bowl, pot or cup joins its outer wall through the rim
  # the outer wall traces in front of it, session 7). Parameters chosen on
  # osd-learn, the only OSD split here.
  - name: surfelgrasp
    label: surfelgrasp-variant
    set: {run_grasping: false, surfels.normal_split.enabled: true, surfels.normal_split.wide_crease: true, grouping.coplanarity.occluded_parts: true, grouping.convexity.tangent_planes: true, grouping.container.enabled: true}
  # The variant with the noise-adaptive normal window and the per-frame axial
  # noise estimate (Table 1's surfelgrasp-noise-window-estimated setting;
  # method_notes "Session 8: per-frame depth noise"): osd-learn reads
  # 1.04-1.16e-3 /m at 0.77 m, where the windows barely grow.
  - name: surfelgrasp
    label: surfelgrasp-variant-noise-window-estimated
    set: {run_grasping: false, surfels.normal_split.enabled: true, surfels.normal_split.wide_crease: true, grouping.coplanarity.occluded_parts: true, grouping.convexity.tangent_planes: true, grouping.container.enabled: true, normals.target_noise_rad: 0.045, normals.estimate_axial_noise: true}
  - name: lccp
    set: {run_grasping: false}
  - name: cpc
    set: {run_grasping: false}
  - name: tabletop
    set: {run_grasping: false}
metrics: [osd_precision_recall, boundary_recall, undersegmentation]

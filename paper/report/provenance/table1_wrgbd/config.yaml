# Table 1 of Asif et al. (ECCV 2014): percentage of objects detected per
# category on the Washington RGB-D Scenes dataset (a GT box counts as
# detected when an object hypothesis' box has IoU >= 0.5 with it). The
# aggregate rows `metric: wrgbd_detected, over: boxes, group:
# category:<name>` are the table's cells, `wrgbd_category_average` its
# "Average" column.
name: table1_wrgbd
description: "Table 1: objects detected per category on WRGBD Scenes (IoU >= 0.5)"
datasets:
  - kind: wrgbd
    root: rgbd-scenes
    split: scenes
    fallback: {count: 6}
# The baselines run with run_grasping false: these tables score segmentation
# only, and their grasp selection needs the paper's surfels (a frame where
# the surfels fail would fail the baseline too).
methods:
  - name: surfelgrasp
    set: {run_grasping: false}
  # Not in the paper (which does not say how normals are estimated): the
  # normal window widened until the Kinect's axial noise at the pixel's
  # depth gives normals of 0.04 rad noise (normals.target_noise_rad,
  # method_notes "Far range: the noise-adaptive normal window"). At WRGBD's
  # 1-1.5 m the metric 5 mm window is 2 px and the comparator shatters the
  # objects. 0.04 chosen on 24 generated WRGBD-like frames (seed 2); neutral
  # on osd-learn.
  - name: surfelgrasp
    label: surfelgrasp-noise-window
    set: {run_grasping: false, normals.target_noise_rad: 0.04}
  # The same window with the axial noise coefficient measured on each frame
  # (normals.estimate_axial_noise; second differences of 1/z, method_notes
  # "Session 8: per-frame depth noise") instead of the Kinect v1 value. The
  # estimate counts the 1/8 px disparity steps as noise (1.67e-3 /m here
  # against the model's 1.425e-3), so the target is 0.045 (chosen on the
  # same 24 generated frames, seed 2). One setting for Tables 1-3: Cornell's
  # smoother depth reads 5.3e-4 /m and osd-learn 1.1e-3 /m.
  - name: surfelgrasp
    label: surfelgrasp-noise-window-estimated
    set: {run_grasping: false, normals.target_noise_rad: 0.045, normals.estimate_axial_noise: true}
  - name: lccp
    set: {run_grasping: false}
  - name: cpc
    set: {run_grasping: false}
  - name: tabletop
    set: {run_grasping: false}
metrics: [wrgbd_detection]
metric_options: {wrgbd_iou_threshold: 0.5}

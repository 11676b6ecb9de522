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
  - name: lccp
    set: {run_grasping: false}
  - name: cpc
    set: {run_grasping: false}
  - name: tabletop
    set: {run_grasping: false}
metrics: [wrgbd_detection]
metric_options: {wrgbd_iou_threshold: 0.5}

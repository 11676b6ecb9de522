# Ablation of the surfel refinement of Sec. 3.1 (Eq. 5-8): none (the
# two-pass labelling only), the paper's annealing, and the Ceres-optimised
# variant; scored on the over-segmentation (boundary recall,
# under-segmentation, number of segments), on the objects (OSD precision /
# recall) and on time.
name: ablation_refinement
description: "Ablation: surfel refinement none | annealing | ceres on OSD (mOSD learn)"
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
      refinement: [none, annealing, ceres]
  # The Ceres refiner with N_max = 5 rounds instead of the default 2
  # (the quality/time trade of surfel_options.h's max_rounds).
  - name: surfelgrasp
    label: surfelgrasp-ceres-5-rounds
    set: {run_grasping: false, refinement: ceres, refinement.ceres.max_rounds: 5}
metrics: [boundary_recall, undersegmentation, osd_precision_recall]

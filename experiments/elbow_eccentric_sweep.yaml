# Parameter sweep over the eccentric elbow study (elbow_eccentric_60lb.yaml): which motor-unit
# settings still let the flexors brake a 60 lb weight, and how much force they develop.
#   FMU    share of motor units recruited: 60, 80, 100 %
#   RECTIM time to recruit 100 % of them:  0.05 s, 0.2 s
#   DEL    delay before recruitment:       0 s, 0.05 s
# 3 x 2 x 2 = 12 cases, numbered c001-c012 with FMU varying slowest.
# The base starts its muscles already recruited, which would make RECTIM and DEL irrelevant;
# here they start at rest, so the weight drops while the flexors build up force (a catch).
# Run: atb sweep experiments/elbow_eccentric_sweep.yaml -o results
name: elbow_eccentric_sweep
description: FMU x RECTIM x DEL for the eccentric 60 lb elbow study, muscles starting at rest
base: elbow_eccentric_60lb.yaml
set:
  muscle_parameters.all.start_recruited: false
design:
  kind: grid
  factors:
    - {parameter: fmu, muscles: all, values: [60, 80, 100]}
    - {parameter: rectim, muscles: all, values: [0.05 s, 0.2 s]}
    - {parameter: del, muscles: all, values: [0 s, 0.05 s]}
metrics:
  - peak_force_brachialis_N
  - peak_force_biceps_long_N
  - peak_force_brachioradialis_N
  - brachialis_force_at_120deg_N
  - brachialis_force_at_150deg_N
  - time_to_170deg_s
outputs: {per_case: false}

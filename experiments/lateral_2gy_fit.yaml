# Identification study (issue 12, item 4): is there a setting of the neck and trunk muscles inside
# stated physiological bounds that reproduces the report's 2 g lateral result (report VII.A,
# Fig. 16): the upper-torso roll at 256 ms 20 deg smaller than the control's, and the muscle case
# lagging the control by up to 40 ms?  Run: atb fit experiments/lateral_2gy_fit.yaml -o results
#
# Bounds and their sources (the report's own parameter ranges, card F.8 / HINPUT / section IV):
#   FTYP1   percent Type I motor units, 1-99 %        report: "range: 0-100", HINPUT keeps it
#                                                     in (0, 100)
#   FMU     percent motor units recruited, 10-100 %   report: "0 %, no muscle activity, to 100 %,
#                                                     maximum voluntary contraction"
#   RECTIM  time to recruit 100 %, 0.1-1 s            report: "a maximum rate of 100 % mu recruited
#                                                     in 100 msec to much slower rates in seconds"
#                                                     (0.1 s is the ballistic limit HINPUT enforces)
#   DEL     delay before recruitment, 0-0.2 s         report: "10-30 msec ... nerve conduction,
#                                                     150-200 msec ... reaction times"
#   FSCALE multiplier per region, 0.5-1.5             a project choice: the report's FSCALE is the
#                                                     cadaver cross-section x 100 N/cm^2 (Hatze
#                                                     1981), the upper end of the specific tensions
#                                                     in the literature (about 30-100 N/cm^2), and
#                                                     cadaver areas understate living ones; +-50 %
#                                                     covers both uncertainties
# FTYP1 and RECTIM one value for all 34 sections; FMU, DEL and the FSCALE multiplier one value per
# region (the 19 neck and the 15 trunk sections), so that the search can weaken, delay or switch
# down the neck muscles that roll the upper torso the wrong way. The start is the published setting.
# The control has no muscles, so it does not depend on these values: the fit runs it once (its
# muscle_parameters are cleared, since per-muscle values of absent muscles would not load).
name: lateral_2gy_identification
description: FTYP1, FMU, RECTIM, DEL and FSCALE per region against 20 deg and 40 ms
base: lateral_2gy.yaml
set:
  control.set.muscle_parameters: "{}"
parameters:
  - {parameter: ftyp1, muscles: all, min: 1, max: 99, start: 50}
  - {parameter: rectim, muscles: all, min: 0.1 s, max: 1 s, start: 0.1 s}
  - {parameter: fmu, muscles: "region:neck", name: "fmu[neck]", min: 10, max: 100, start: 100}
  - {parameter: fmu, muscles: "region:trunk", name: "fmu[trunk]", min: 10, max: 100, start: 100}
  - {parameter: del, muscles: "region:neck", name: "del[neck]", min: 0 s, max: 0.2 s, start: 0 s}
  - {parameter: del, muscles: "region:trunk", name: "del[trunk]", min: 0 s, max: 0.2 s, start: 0 s}
  - {parameter: fscale_factor, muscles: "region:neck", name: "fscale_factor[neck]", min: 0.5, max: 1.5, start: 1}
  - {parameter: fscale_factor, muscles: "region:trunk", name: "fscale_factor[trunk]", min: 0.5, max: 1.5, start: 1}
targets:
  - {metric: roll_reduction_deg_256ms, value: 20, weight: 1}     # deg^-2
  - {metric: lag_ms, value: 40, weight: 0.25}                    # ms^-2: 2 ms count as 1 deg
optimizer:
  global: crs2
  global_evaluations: 300
  local: bobyqa
  local_evaluations: 100
  seed: 12
  local_step: 0.05

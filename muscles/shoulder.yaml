# Shoulder musculature, right side: Freivalds (1988), "Incorporation of active elements into
# the Articulated Total Body model", Appendix E, Table 7 (origins, insertions, FSCALE);
# anatomy, actions and cross-sectional areas from Appendix A, Table 2.
# Transcribed from Freivalds's Tables 6-10, typed from an OCR'd copy of the
# report; every number here is the published one. The points were measured by hand from anatomy
# photographs for a body that may not be the GEBOD 50th-percentile male of bodies/. Suspect values
# (from reading the tables against the report's text and anatomy, and while transcribing) are flagged in `note:`; where
# there is a concrete fix, a named entry under `corrections:` gives it. The published values are the
# default; an experiment may choose a correction by name.
#
# Points: inches in the ATB segment frame (origin at the segment's centre of mass, x forward, y right,
# z down; see bodies/gebod_50th_male.yaml). fscale: FSCALE in lbf; for each muscle the sections' values
# add up to its Table 2 cross-sectional area x 22 lbf/cm^2 (about 100 N/cm^2) to within 0.2 %.
# The loader converts to SI and mirrors every muscle for the left side: y -> -y, R* segments -> L*
# (RUL -> LUL, RLL -> LLL, RF -> LF, RUA -> LUA, RLA -> LLA; LT CT UT N H stay). Muscle ids are
# <muscle>[_<section>]_<r|l>, e.g. deltoid_a_r, supraspinatus_l.
# Each muscle belongs to exactly one functional group; where the report lists several actions, the
# comment on `group:` names the others. Reciprocal inhibition: while a group is voluntarily recruited,
# the commands of its antagonist groups are 0 (their passive forces remain).
region: shoulder
table: 7
source: "Freivalds (1988), Incorporation of active elements into the ATB model, Appendix E, Table 7; anatomy and areas Table 2"
units: {length: in, force: lbf, time: s}
side: right
defaults:            # per-file motor-unit defaults; experiments may override per muscle
  variant: freivalds
  ftyp1: 50          # percent Type I motor units
  fmu: 100           # percent motor units recruited
  rectim: 0.1        # s, time to recruit 100 %
  del: 0.0           # s, delay before recruitment
# Actions from Table 2 (the report's, even where anatomy texts name rotation first).
groups:              # functional groups; reciprocal inhibition zeroes the antagonists' commands
  - name: shoulder_abductors
    action: abduction of arm
    antagonists: [shoulder_adductors]
  - name: shoulder_adductors
    action: adduction of arm
    antagonists: [shoulder_abductors]
  - name: shoulder_flexors
    action: flexion of arm
    antagonists: [shoulder_extensors]
  - name: shoulder_extensors
    action: extension of arm
    antagonists: [shoulder_flexors]
muscles:
  - muscle: deltoid
    section: a    # posterior part (origin x < 0)
    table_row: 1
    group: shoulder_abductors
    fscale: 121.11
    origin: {segment: UT, point: [-0.79, 6.49, -3.81]}
    insertion: {segment: RUA, point: [0.39, 0.39, 0.07]}
  - muscle: deltoid
    section: b    # anterior part (origin x > 0)
    table_row: 1
    group: shoulder_abductors
    fscale: 121.11
    origin: {segment: UT, point: [0.79, 6.49, -3.81]}
    insertion: {segment: RUA, point: [0.39, 0.39, 0.07]}
  - muscle: supraspinatus
    table_row: 2
    group: shoulder_abductors
    fscale: 72.6
    origin: {segment: UT, point: [0.0, 3.74, -1.85]}
    insertion: {segment: RUA, point: [0.0, 1.57, -5.83]}
  - muscle: pectoralis_major
    section: a    # sternal part
    table_row: 3
    group: shoulder_adductors
    fscale: 74.8
    origin: {segment: UT, point: [2.0, 0.0, -0.28]}
    insertion: {segment: RUA, point: [0.39, 0.39, -1.9]}
  - muscle: pectoralis_major
    section: b    # clavicular part
    table_row: 3
    group: shoulder_adductors
    fscale: 74.8
    origin: {segment: UT, point: [2.0, 3.34, -2.64]}
    insertion: {segment: RUA, point: [0.39, 0.39, -1.9]}
  - muscle: latissimus_dorsi
    section: a    # from the centre torso (lumbar)
    table_row: 4
    group: shoulder_adductors
    fscale: 59.18
    origin: {segment: CT, point: [-2.0, 0.0, 3.85]}
    insertion: {segment: RUA, point: [0.0, 0.39, -2.68]}
  - muscle: latissimus_dorsi
    section: b    # from the upper torso (thoracic)
    table_row: 4
    group: shoulder_adductors
    fscale: 59.18
    origin: {segment: UT, point: [-2.0, 0.0, 0.71]}
    insertion: {segment: RUA, point: [0.0, 0.39, -2.68]}
  - muscle: teres_major
    table_row: 5
    group: shoulder_adductors
    fscale: 109.34
    origin: {segment: UT, point: [0.0, 4.92, 2.09]}
    insertion: {segment: RUA, point: [0.0, -0.39, -3.08]}
  - muscle: teres_minor
    table_row: 6
    group: shoulder_adductors
    fscale: 34.54
    origin: {segment: UT, point: [0.0, 5.71, 0.51]}
    insertion: {segment: RUA, point: [0.0, 0.39, -5.44]}
  - muscle: subscapularis
    table_row: 7
    group: shoulder_flexors
    fscale: 217.8
    origin: {segment: UT, point: [0.39, 4.92, 0.51]}
    insertion: {segment: RUA, point: [0.59, 0.59, -5.44]}
  - muscle: coracobrachialis
    table_row: 8
    group: shoulder_flexors
    fscale: 33.44
    origin: {segment: UT, point: [1.57, 7.28, -3.23]}
    insertion: {segment: RUA, point: [0.0, -0.39, -0.72]}
  - muscle: infraspinatus
    table_row: 9
    group: shoulder_extensors
    fscale: 131.56
    origin: {segment: UT, point: [-0.39, 4.52, -0.28]}
    insertion: {segment: RUA, point: [0.0, 0.59, -5.44]}

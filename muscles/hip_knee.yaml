# Hip and knee musculature, right side: Freivalds (1988), "Incorporation of active elements into
# the Articulated Total Body model", Appendix E, Table 8 (origins, insertions, FSCALE);
# anatomy, actions and cross-sectional areas from Appendix A, Table 3.
# Transcribed from Freivalds's Tables 6-10, typed from an OCR'd copy of the
# report; every number here is the published one. The points were measured by hand from anatomy
# photographs for a body that may not be the GEBOD 50th-percentile male of bodies/. Suspect values
# (from reading the tables against the report's text and anatomy, and while transcribing) are flagged in `note:`; where
# there is a concrete fix, a named entry under `corrections:` gives it. The published values are the
# default; an experiment may choose a correction by name.
#
# Points: inches in the ATB segment frame (origin at the segment's centre of mass, x forward, y right,
# z down; see bodies/gebod_50th_male.yaml). fscale: FSCALE in lbf; for each muscle the sections' values
# add up to its Table 3 cross-sectional area x 22 lbf/cm^2 (about 100 N/cm^2) to within 0.2 %.
# The loader converts to SI and mirrors every muscle for the left side: y -> -y, R* segments -> L*
# (RUL -> LUL, RLL -> LLL, RF -> LF, RUA -> LUA, RLA -> LLA; LT CT UT N H stay). Muscle ids are
# <muscle>[_<section>]_<r|l>, e.g. gluteus_medius_r, quadriceps_b_l.
# Each muscle belongs to exactly one functional group; where the report lists several actions, the
# comment on `group:` names the others. Reciprocal inhibition: while a group is voluntarily recruited,
# the commands of its antagonist groups are 0 (their passive forces remain).
region: hip_knee
table: 8
source: "Freivalds (1988), Incorporation of active elements into the ATB model, Appendix E, Table 8; anatomy and areas Table 3"
units: {length: in, force: lbf, time: s}
side: right
defaults:            # per-file motor-unit defaults; experiments may override per muscle
  variant: freivalds
  ftyp1: 50          # percent Type I motor units
  fmu: 100           # percent motor units recruited
  rectim: 0.1        # s, time to recruit 100 %
  del: 0.0           # s, delay before recruitment
# Actions from Table 3. Primary action = the first one Table 3 lists, except that a section arising
# from the thigh (segment RUL) crosses only the knee and takes its knee action (biceps femoris b,
# quadriceps b). Table 3 lists no ankle action; gastrocnemius also crosses the ankle.
groups:              # functional groups; reciprocal inhibition zeroes the antagonists' commands
  - name: hip_abductors
    action: abduction of thigh
    antagonists: [hip_adductors]
  - name: hip_adductors
    action: adduction of thigh
    antagonists: [hip_abductors]
  - name: hip_flexors
    action: flexion of thigh
    antagonists: [hip_extensors]
  - name: hip_extensors
    action: extension of thigh
    antagonists: [hip_flexors]
  - name: knee_flexors
    action: flexion of leg
    antagonists: [knee_extensors]
  - name: knee_extensors
    action: extension of leg
    antagonists: [knee_flexors]
muscles:
  - muscle: gluteus_medius
    table_row: 1
    group: hip_abductors
    fscale: 465.96
    origin: {segment: LT, point: [-1.46, 0.0, -2.23]}
    insertion: {segment: RUL, point: [-1.97, 5.88, -8.21]}
    note: >-
      Insertion y = 5.88 in lies outside the GEBOD thigh (docs/musculature-notes.md item 1); correction
      insertion_y_from_midline reads it as measured from the mid-sagittal plane. Even corrected, the
      point lies just outside the thigh ellipsoid near its upper end (normalised ellipsoid radius
      2.07 published, 1.13 corrected).
    corrections:
      - name: insertion_y_from_midline
        reason: >-
          docs/musculature-notes.md item 1: y = 5.88 in lies beyond the GEBOD thigh ellipsoid, which
          reaches only y = -0.327 + 3.372 = 3.05 in (bodies/gebod_50th_male.yaml); the value fits a y measured from the
          body's mid-sagittal plane, and the RUL centre of mass is 4.10 in from it in the GEBOD
          standing reference (bodies/gebod_50th_male.yaml): y = 5.88 - 4.10 = 1.78 in. x and z kept as
          published.
        insertion: {segment: RUL, point: [-1.97, 1.78, -8.21]}
  - muscle: gluteus_minimus
    table_row: 2
    group: hip_abductors
    fscale: 211.2
    origin: {segment: LT, point: [0.0, 0.0, -1.44]}
    insertion: {segment: RUL, point: [-1.18, 5.88, -8.21]}
    note: >-
      Insertion y = 5.88 in lies outside the GEBOD thigh (docs/musculature-notes.md item 1); correction
      insertion_y_from_midline reads it as measured from the mid-sagittal plane. Even corrected, the
      point lies just outside the thigh ellipsoid near its upper end (normalised ellipsoid radius
      2.02 published, 1.03 corrected).
    corrections:
      - name: insertion_y_from_midline
        reason: >-
          docs/musculature-notes.md item 1: y = 5.88 in lies beyond the GEBOD thigh ellipsoid, which
          reaches only y = -0.327 + 3.372 = 3.05 in (bodies/gebod_50th_male.yaml); the value fits a y measured from the
          body's mid-sagittal plane, and the RUL centre of mass is 4.10 in from it in the GEBOD
          standing reference (bodies/gebod_50th_male.yaml): y = 5.88 - 4.10 = 1.78 in. x and z kept as
          published.
        insertion: {segment: RUL, point: [-1.18, 1.78, -8.21]}
  - muscle: tensor_fasciae_latae
    table_row: 3
    group: hip_abductors    # also flexion of thigh
    fscale: 54.56
    origin: {segment: LT, point: [-1.57, 0.0, -2.23]}
    insertion: {segment: RUL, point: [-1.97, 5.49, -5.26]}
    note: >-
      Insertion y = 5.49 in lies outside the GEBOD thigh (docs/musculature-notes.md item 1); correction
      insertion_y_from_midline reads it as measured from the mid-sagittal plane.
    corrections:
      - name: insertion_y_from_midline
        reason: >-
          docs/musculature-notes.md item 1: y = 5.49 in lies beyond the GEBOD thigh ellipsoid, which
          reaches only y = -0.327 + 3.372 = 3.05 in (bodies/gebod_50th_male.yaml); the value fits a y measured from the
          body's mid-sagittal plane, and the RUL centre of mass is 4.10 in from it in the GEBOD
          standing reference (bodies/gebod_50th_male.yaml): y = 5.49 - 4.10 = 1.39 in. x and z kept as
          published.
        insertion: {segment: RUL, point: [-1.97, 1.39, -5.26]}
  - muscle: obturator_internus
    table_row: 4
    group: hip_abductors
    fscale: 86.02
    origin: {segment: LT, point: [0.0, 1.95, 3.68]}
    insertion: {segment: RUL, point: [-1.18, 3.49, -8.88]}
    note: >-
      Insertion y = 3.49 in lies outside the GEBOD thigh (docs/musculature-notes.md item 1); correction
      insertion_y_from_midline reads it as measured from the mid-sagittal plane.
    corrections:
      - name: insertion_y_from_midline
        reason: >-
          docs/musculature-notes.md item 1: y = 3.49 in lies beyond the GEBOD thigh ellipsoid, which
          reaches only y = -0.327 + 3.372 = 3.05 in (bodies/gebod_50th_male.yaml); the value fits a y measured from the
          body's mid-sagittal plane, and the RUL centre of mass is 4.10 in from it in the GEBOD
          standing reference (bodies/gebod_50th_male.yaml): y = 3.49 - 4.10 = -0.61 in. x and z kept as
          published.
        insertion: {segment: RUL, point: [-1.18, -0.61, -8.88]}
  - muscle: adductor_longus
    table_row: 5
    group: hip_adductors    # also flexion of thigh
    fscale: 110.66
    origin: {segment: LT, point: [0.0, 0.76, 3.28]}
    insertion: {segment: RUL, point: [-1.18, 4.7, -1.32]}
    note: >-
      Insertion y = 4.7 in lies outside the GEBOD thigh (docs/musculature-notes.md item 1); correction
      insertion_y_from_midline reads it as measured from the mid-sagittal plane.
    corrections:
      - name: insertion_y_from_midline
        reason: >-
          docs/musculature-notes.md item 1: y = 4.7 in lies beyond the GEBOD thigh ellipsoid, which
          reaches only y = -0.327 + 3.372 = 3.05 in (bodies/gebod_50th_male.yaml); the value fits a y measured from the
          body's mid-sagittal plane, and the RUL centre of mass is 4.10 in from it in the GEBOD
          standing reference (bodies/gebod_50th_male.yaml): y = 4.7 - 4.10 = 0.60 in. x and z kept as
          published.
        insertion: {segment: RUL, point: [-1.18, 0.60, -1.32]}
  - muscle: adductor_brevis
    table_row: 6
    group: hip_adductors    # also flexion of thigh
    fscale: 99.88
    origin: {segment: LT, point: [0.0, 1.55, 3.68]}
    insertion: {segment: RUL, point: [-1.18, 4.7, -3.09]}
    note: >-
      Insertion y = 4.7 in lies outside the GEBOD thigh (docs/musculature-notes.md item 1); correction
      insertion_y_from_midline reads it as measured from the mid-sagittal plane.
    corrections:
      - name: insertion_y_from_midline
        reason: >-
          docs/musculature-notes.md item 1: y = 4.7 in lies beyond the GEBOD thigh ellipsoid, which
          reaches only y = -0.327 + 3.372 = 3.05 in (bodies/gebod_50th_male.yaml); the value fits a y measured from the
          body's mid-sagittal plane, and the RUL centre of mass is 4.10 in from it in the GEBOD
          standing reference (bodies/gebod_50th_male.yaml): y = 4.7 - 4.10 = 0.60 in. x and z kept as
          published.
        insertion: {segment: RUL, point: [-1.18, 0.60, -3.09]}
  - muscle: adductor_magnus
    section: a
    table_row: 7
    group: hip_adductors    # also flexion of thigh
    fscale: 226.38
    origin: {segment: LT, point: [0.0, 3.13, 3.68]}
    insertion: {segment: RUL, point: [-1.18, 4.7, -6.44]}
    note: >-
      Insertion y = 4.7 in lies outside the GEBOD thigh (docs/musculature-notes.md item 1); correction
      insertion_y_from_midline reads it as measured from the mid-sagittal plane.
    corrections:
      - name: insertion_y_from_midline
        reason: >-
          docs/musculature-notes.md item 1: y = 4.7 in lies beyond the GEBOD thigh ellipsoid, which
          reaches only y = -0.327 + 3.372 = 3.05 in (bodies/gebod_50th_male.yaml); the value fits a y measured from the
          body's mid-sagittal plane, and the RUL centre of mass is 4.10 in from it in the GEBOD
          standing reference (bodies/gebod_50th_male.yaml): y = 4.7 - 4.10 = 0.60 in. x and z kept as
          published.
        insertion: {segment: RUL, point: [-1.18, 0.60, -6.44]}
  - muscle: adductor_magnus
    section: b
    table_row: 7
    group: hip_adductors    # also flexion of thigh
    fscale: 226.38
    origin: {segment: LT, point: [0.0, 1.55, 3.68]}
    insertion: {segment: RUL, point: [-1.18, 4.7, -8.8]}
    note: >-
      Insertion y = 4.7 in lies outside the GEBOD thigh (docs/musculature-notes.md item 1); correction
      insertion_y_from_midline reads it as measured from the mid-sagittal plane.
    corrections:
      - name: insertion_y_from_midline
        reason: >-
          docs/musculature-notes.md item 1: y = 4.7 in lies beyond the GEBOD thigh ellipsoid, which
          reaches only y = -0.327 + 3.372 = 3.05 in (bodies/gebod_50th_male.yaml); the value fits a y measured from the
          body's mid-sagittal plane, and the RUL centre of mass is 4.10 in from it in the GEBOD
          standing reference (bodies/gebod_50th_male.yaml): y = 4.7 - 4.10 = 0.60 in. x and z kept as
          published.
        insertion: {segment: RUL, point: [-1.18, 0.60, -8.8]}
  - muscle: pectineus
    table_row: 8
    group: hip_adductors    # also flexion of thigh
    fscale: 54.34
    origin: {segment: LT, point: [0.787, 1.55, 0.92]}
    insertion: {segment: RUL, point: [-1.18, 1.0, -5.06]}
  - muscle: quadratus_femoris
    table_row: 9
    group: hip_adductors
    fscale: 64.02
    origin: {segment: LT, point: [-0.79, 1.95, 3.68]}
    insertion: {segment: RUL, point: [-2.36, -1.97, -7.62]}
  - muscle: obturator_externus
    table_row: 10
    group: hip_adductors
    fscale: 108.9
    origin: {segment: LT, point: [0.0, 1.95, 3.68]}
    insertion: {segment: RUL, point: [-1.18, -1.97, -8.8]}
  - muscle: gluteus_maximus
    section: a
    table_row: 11
    group: hip_extensors
    fscale: 323.62
    origin: {segment: LT, point: [0.0, -3.15, -0.65]}
    insertion: {segment: RUL, point: [-1.18, 1.38, -4.47]}
    note: >-
      Origin y = -3.15 in is 3.15 in to the left of the mid-sagittal plane, on the other side of the
      body, and x = 0 is not posterior, whereas the right gluteus maximus arises from the right
      posterior iliac crest and sacrum (Table 3). Possibly a lost sign; found while transcribing,
      not in docs/musculature-notes.md; not corrected.
  - muscle: gluteus_maximus
    section: b
    table_row: 11
    group: hip_extensors
    fscale: 323.62
    origin: {segment: LT, point: [0.0, 0.0, 0.0]}
    insertion: {segment: RUL, point: [-1.18, 1.38, -4.47]}
    note: >-
      Origin (0, 0, 0) is the LT centre of mass itself, inside the pelvis rather than on the sacrum
      (found while transcribing, not in docs/musculature-notes.md; not corrected).
  - muscle: semimembranosus
    table_row: 12
    group: hip_extensors    # also flexion of leg
    fscale: 285.34
    origin: {segment: LT, point: [-1.57, 0.0, 2.49]}
    insertion: {segment: RLL, point: [0.0, -1.18, -7.14]}
  - muscle: semitendinosus
    table_row: 13
    group: hip_extensors    # also flexion of leg
    fscale: 95.26
    origin: {segment: LT, point: [-1.97, 0.0, 2.49]}
    insertion: {segment: RLL, point: [0.39, -0.79, -4.39]}
  - muscle: biceps_femoris
    section: a    # long head, from the pelvis
    table_row: 14
    group: hip_extensors    # also flexion of leg
    fscale: 129.8
    origin: {segment: LT, point: [-1.77, 1.18, 2.49]}
    insertion: {segment: RLL, point: [0.0, 1.57, -7.14]}
  - muscle: biceps_femoris
    section: b    # short head, from the femur
    table_row: 14
    group: knee_flexors    # arises from the thigh: knee only
    fscale: 129.8
    origin: {segment: RUL, point: [-1.18, 1.18, -0.53]}
    insertion: {segment: RLL, point: [0.0, 1.57, -7.14]}
  - muscle: quadriceps
    section: a    # rectus femoris, from the pelvis
    table_row: 15
    group: hip_flexors    # also extension of leg
    fscale: 308.0
    origin: {segment: LT, point: [0.0, 0.0, -0.23]}
    insertion: {segment: RLL, point: [1.18, 0.0, -7.93]}
  - muscle: quadriceps
    section: b    # vasti, from the femur
    table_row: 15
    group: knee_extensors    # arises from the thigh: knee only
    fscale: 924.0
    origin: {segment: RUL, point: [0.0, 1.18, 0.65]}
    insertion: {segment: RLL, point: [1.18, 0.0, -7.93]}
  - muscle: iliopsoas
    section: a    # iliacus, from the pelvis
    table_row: 16
    group: hip_flexors
    fscale: 165.66
    origin: {segment: LT, point: [0.0, -0.39, 3.41]}
    insertion: {segment: RUL, point: [-1.18, 0.79, -6.44]}
    note: >-
      Origin z = 3.41 in is 1.9 in below the GEBOD hip centre (z = 1.52 in LT) and y = -0.39 in is
      slightly left of the midline, whereas the iliacus arises from the iliac fossa above the hip
      (Table 3). Found while transcribing, not in docs/musculature-notes.md; not corrected.
  - muscle: iliopsoas
    section: b    # psoas, from the centre torso
    table_row: 16
    group: hip_flexors
    fscale: 165.66
    origin: {segment: CT, point: [0.0, 0.0, -0.17]}
    insertion: {segment: RUL, point: [-1.18, 0.79, -6.44]}
  - muscle: gastrocnemius
    table_row: 17
    group: knee_flexors    # crosses the ankle too (no ankle group)
    fscale: 344.52
    origin: {segment: RUL, point: [0.0, 0.0, 8.52]}
    insertion: {segment: RF, point: [0.0, 0.0, -1.5]}
    note: >-
      In the GEBOD foot frame (z along the foot, forward; x up) the insertion (0, 0, -1.5) lies 1.26
      in forward of and 1.37 in below the ankle centre (1.37, -0.33, -2.76), so the muscle would
      dorsiflex the foot; the calcaneus lies behind the ankle. The report's foot frame may have been
      oriented differently. Found while transcribing, not in docs/musculature-notes.md; not corrected.
  - muscle: popliteus
    table_row: 18
    group: knee_flexors    # also rotation of leg
    fscale: 43.78
    origin: {segment: RUL, point: [-1.18, -1.57, 9.7]}
    insertion: {segment: RLL, point: [-0.79, 0.0, -5.57]}
  - muscle: gracilis
    table_row: 19
    group: knee_flexors    # also adduction of thigh
    fscale: 35.86
    origin: {segment: LT, point: [-0.39, 0.76, 3.67]}
    insertion: {segment: RLL, point: [0.39, -0.79, -5.17]}
  - muscle: sartorius
    table_row: 20
    group: knee_flexors    # also flexion of thigh
    fscale: 34.1
    origin: {segment: LT, point: [-1.57, 0.0, -1.05]}
    insertion: {segment: RLL, point: [0.39, -0.79, -5.17]}

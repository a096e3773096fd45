# Neck musculature, right side: Freivalds (1988), "Incorporation of active elements into
# the Articulated Total Body model", Appendix E, Table 9 (origins, insertions, FSCALE);
# anatomy, actions and cross-sectional areas from Appendix A, Table 4.
# Transcribed from Freivalds's Tables 6-10, typed from an OCR'd copy of the
# report; every number here is the published one. The points were measured by hand from anatomy
# photographs for a body that may not be the GEBOD 50th-percentile male of bodies/. Suspect values
# (from reading the tables against the report's text and anatomy, and while transcribing) are flagged in `note:`; where
# there is a concrete fix, a named entry under `corrections:` gives it. The published values are the
# default; an experiment may choose a correction by name.
#
# Points: inches in the ATB segment frame (origin at the segment's centre of mass, x forward, y right,
# z down; see bodies/gebod_50th_male.yaml). fscale: FSCALE in lbf; for each muscle the sections' values
# add up to its Table 4 cross-sectional area x 22 lbf/cm^2 (about 100 N/cm^2) to within 0.2 %.
# The loader converts to SI and mirrors every muscle for the left side: y -> -y, R* segments -> L*
# (RUL -> LUL, RLL -> LLL, RF -> LF, RUA -> LUA, RLA -> LLA; LT CT UT N H stay). Muscle ids are
# <muscle>[_<section>]_<r|l>, e.g. longus_capitis_r, levator_scapulae_l.
# Each muscle belongs to exactly one functional group; where the report lists several actions, the
# comment on `group:` names the others. Reciprocal inhibition: while a group is voluntarily recruited,
# the commands of its antagonist groups are 0 (their passive forces remain).
region: neck
table: 9
source: "Freivalds (1988), Incorporation of active elements into the ATB model, Appendix E, Table 9; anatomy and areas Table 4"
units: {length: in, force: lbf, time: s}
side: right
defaults:            # per-file motor-unit defaults; experiments may override per muscle
  variant: freivalds
  ftyp1: 50          # percent Type I motor units
  fmu: 100           # percent motor units recruited
  rectim: 0.1        # s, time to recruit 100 %
  del: 0.0           # s, delay before recruitment
# Actions from Table 4 (head and neck movements pooled). A lateral flexor's antagonist is the same
# group of the other side, which a side-free group name cannot express, so the lateral flexors
# name no antagonists.
groups:              # functional groups; reciprocal inhibition zeroes the antagonists' commands
  - name: neck_flexors
    action: flexion of head and neck
    antagonists: [neck_extensors]
  - name: neck_extensors
    action: extension of head and neck
    antagonists: [neck_flexors]
  - name: neck_lateral_flexors
    action: lateral flexion of head and neck
    antagonists: []
muscles:
  - muscle: longus_capitis
    table_row: 1
    group: neck_flexors
    fscale: 16.5
    origin: {segment: N, point: [-0.75, 1.0, -0.54]}
    insertion: {segment: H, point: [1.54, 0.39, 3.18]}
  - muscle: rectus_capitis_anterior
    table_row: 2
    group: neck_flexors    # also rotation of head (Table 4's 'notation')
    fscale: 5.5
    origin: {segment: N, point: [-0.75, 1.0, -2.52]}
    insertion: {segment: H, point: [1.26, 0.39, 3.18]}
  - muscle: rectus_capitis_lateralis
    table_row: 3
    group: neck_lateral_flexors
    fscale: 5.5
    origin: {segment: N, point: [-0.75, 1.0, -2.52]}
    insertion: {segment: H, point: [0.87, 1.18, 3.18]}
  - muscle: rectus_capitis_posterior_major
    table_row: 4
    group: neck_extensors    # also lateral flexion
    fscale: 11.0
    origin: {segment: N, point: [-0.75, 0.0, -1.86]}
    insertion: {segment: H, point: [-0.55, 0.94, 2.83]}
  - muscle: rectus_capitis_posterior_minor
    table_row: 5
    group: neck_extensors    # also lateral flexion
    fscale: 8.47
    origin: {segment: N, point: [-0.75, 0.0, -2.52]}
    insertion: {segment: H, point: [-0.55, 0.31, 2.98]}
  - muscle: obliquus_capitis_superior
    table_row: 6
    group: neck_extensors    # also lateral rotation
    fscale: 22.0
    origin: {segment: N, point: [-0.75, 1.0, -2.52]}
    insertion: {segment: H, point: [-0.55, 1.38, 2.67]}
  - muscle: splenius_capitis
    table_row: 7
    group: neck_extensors    # also lateral flexion
    fscale: 26.84
    origin: {segment: N, point: [-0.75, 0.0, 2.16]}
    insertion: {segment: H, point: [-0.39, 1.57, 2.67]}
  - muscle: longissimus_capitis
    table_row: 8
    group: neck_extensors    # also lateral flexion
    fscale: 11.0
    origin: {segment: N, point: [-0.75, 1.0, 2.16]}
    insertion: {segment: H, point: [0.08, 1.34, 2.67]}
  - muscle: spinalis_capitis
    table_row: 9
    group: neck_extensors    # also lateral flexion
    fscale: 11.0
    origin: {segment: N, point: [-0.75, 1.0, 2.16]}
    insertion: {segment: H, point: [-0.87, 0.24, 2.83]}
  - muscle: semispinalis_capitis
    table_row: 10
    group: neck_extensors    # also lateral flexion
    fscale: 52.36
    origin: {segment: N, point: [-0.75, 1.0, 2.16]}
    insertion: {segment: H, point: [-1.42, 0.79, 2.67]}
  - muscle: trapezius
    table_row: 11
    group: neck_extensors    # also lateral flexion
    fscale: 233.2
    origin: {segment: UT, point: [0.0, 7.28, -2.35]}
    insertion: {segment: H, point: [-1.42, 0.39, 2.59]}
  - muscle: sternocleidomastoideus
    table_row: 12
    group: neck_lateral_flexors    # also flexion of head
    fscale: 35.2
    origin: {segment: UT, point: [3.0, 0.0, -2.0]}
    insertion: {segment: H, point: [-0.39, 1.57, 2.67]}
  - muscle: levator_scapulae
    table_row: 13
    group: neck_lateral_flexors
    fscale: 390.5
    origin: {segment: UT, point: [-2.0, 4.28, -1.85]}
    insertion: {segment: CT, point: [-0.31, 0.45, -1.85]}
    note: >-
      Table 9 puts the insertion on segment 2 (CT): the muscle then runs 7.8 in down from the upper
      back to the centre torso (9.3 in long in the GEBOD standing reference), whereas Table 4 says
      it inserts on the transverse processes of C1-C3, i.e. segment 4 (N), where the same point
      gives a muscle running 8.7 in up the neck (9.8 in long) (docs/musculature-notes.md item 2). With
      390.5 lbf it is the strongest neck muscle, so the choice matters for the lateral study; see
      correction insertion_on_neck.
    corrections:
      - name: insertion_on_neck
        reason: >-
          docs/musculature-notes.md item 2: Table 4 gives the insertion as the transverse processes of
          C1-C3, which belong to segment 4 (N), not segment 2 (CT); on CT the published point makes
          a vertical muscle from the upper back down to the centre torso. Point kept as published.
        insertion: {segment: N, point: [-0.31, 0.45, -1.85]}
  - muscle: longus_colli
    table_row: 14
    group: neck_flexors
    fscale: 16.5
    origin: {segment: UT, point: [0.75, 0.0, -2.0]}
    insertion: {segment: N, point: [0.75, 0.0, -0.18]}
  - muscle: scalenus
    table_row: 15
    group: neck_flexors    # also lateral flexion
    fscale: 38.5
    origin: {segment: UT, point: [3.0, 2.0, -1.85]}
    insertion: {segment: N, point: [-0.75, 1.0, 0.2]}
  - muscle: splenius_cervicis
    table_row: 16
    group: neck_lateral_flexors
    fscale: 15.4
    origin: {segment: UT, point: [-0.75, 0.0, -1.26]}
    insertion: {segment: N, point: [-0.75, 1.0, -1.86]}
  - muscle: longissimus_cervicis
    table_row: 17
    group: neck_extensors
    fscale: 13.2
    origin: {segment: UT, point: [-0.75, 1.0, -1.26]}
    insertion: {segment: N, point: [-0.75, 1.0, -0.54]}
  - muscle: spinalis_cervicis
    table_row: 18
    group: neck_extensors
    fscale: 27.5
    origin: {segment: UT, point: [-0.75, 0.0, -2.6]}
    insertion: {segment: N, point: [-0.75, 0.0, -1.86]}
  - muscle: semispinalis_cervicis
    table_row: 19
    group: neck_extensors
    fscale: 44.0
    origin: {segment: UT, point: [-0.75, 1.0, -2.6]}
    insertion: {segment: N, point: [-0.75, 0.0, -1.2]}

# Trunk musculature, right side: Freivalds (1988), "Incorporation of active elements into
# the Articulated Total Body model", Appendix E, Table 10 (origins, insertions, FSCALE);
# anatomy, actions and cross-sectional areas from Appendix A, Table 5.
# Transcribed from Freivalds's Tables 6-10, typed from an OCR'd copy of the
# report; every number here is the published one. The points were measured by hand from anatomy
# photographs for a body that may not be the GEBOD 50th-percentile male of bodies/. Suspect values
# (from reading the tables against the report's text and anatomy, and while transcribing) are flagged in `note:`; where
# there is a concrete fix, a named entry under `corrections:` gives it. The published values are the
# default; an experiment may choose a correction by name.
#
# Points: inches in the ATB segment frame (origin at the segment's centre of mass, x forward, y right,
# z down; see bodies/gebod_50th_male.yaml). fscale: FSCALE in lbf; for each muscle the sections' values
# add up to its Table 5 cross-sectional area x 22 lbf/cm^2 (about 100 N/cm^2) to within 0.2 %,
# multifidus excepted (see its note).
# The loader converts to SI and mirrors every muscle for the left side: y -> -y, R* segments -> L*
# (RUL -> LUL, RLL -> LLL, RF -> LF, RUA -> LUA, RLA -> LLA; LT CT UT N H stay). Muscle ids are
# <muscle>[_<section>]_<r|l>, e.g. iliocostalis_lumborum_r, multifidus_a_l.
# Each muscle belongs to exactly one functional group; where the report lists several actions, the
# comment on `group:` names the others. Reciprocal inhibition: while a group is voluntarily recruited,
# the commands of its antagonist groups are 0 (their passive forces remain).
region: trunk
table: 10
source: "Freivalds (1988), Incorporation of active elements into the ATB model, Appendix E, Table 10; anatomy and areas Table 5"
units: {length: in, force: lbf, time: s}
side: right
defaults:            # per-file motor-unit defaults; experiments may override per muscle
  variant: freivalds
  ftyp1: 50          # percent Type I motor units
  fmu: 100           # percent motor units recruited
  rectim: 0.1        # s, time to recruit 100 %
  del: 0.0           # s, delay before recruitment
# Actions from Table 5. The obliques' only listed action is 'compresses abdomen', which moves no
# joint; they get their own group without antagonists. A lateral flexor's antagonist is the same
# group of the other side, which a side-free group name cannot express, so none is named.
groups:              # functional groups; reciprocal inhibition zeroes the antagonists' commands
  - name: trunk_extensors
    action: extension of vertebral column
    antagonists: [trunk_flexors]
  - name: trunk_flexors
    action: flexion of vertebral column
    antagonists: [trunk_extensors]
  - name: trunk_lateral_flexors
    action: lateral flexion of vertebral column
    antagonists: []
  - name: abdominal_compressors
    action: compresses abdomen
    antagonists: []
muscles:
  - muscle: iliocostalis_lumborum
    table_row: 1
    group: trunk_extensors    # also lateral flexion
    fscale: 22.0
    origin: {segment: LT, point: [-1.0, 1.5, 3.85]}
    insertion: {segment: CT, point: [-1.0, 3.0, 0.31]}
  - muscle: iliocostalis_dorsi
    table_row: 2
    group: trunk_extensors    # also lateral flexion
    fscale: 11.0
    origin: {segment: CT, point: [-1.0, 3.0, 0.31]}
    insertion: {segment: UT, point: [-1.0, 3.0, 0.0]}
  - muscle: longissimus_dorsi
    table_row: 3
    group: trunk_extensors    # also lateral flexion
    fscale: 22.0
    origin: {segment: CT, point: [-1.0, 1.5, -0.19]}
    insertion: {segment: UT, point: [-0.75, 1.0, 0.71]}
  - muscle: spinalis_dorsi
    table_row: 4
    group: trunk_extensors    # also lateral flexion
    fscale: 22.0
    origin: {segment: CT, point: [-1.0, 0.0, -4.23]}
    insertion: {segment: UT, point: [-0.75, 1.0, 0.71]}
  - muscle: semispinalis_dorsi
    table_row: 5
    group: trunk_extensors    # also lateral flexion
    fscale: 22.0
    origin: {segment: UT, point: [-0.75, 1.0, 1.89]}
    insertion: {segment: N, point: [-0.75, 1.0, 1.5]}
  - muscle: multifidus
    section: a    # centre torso to upper torso
    table_row: 6
    group: trunk_extensors    # also lateral flexion
    fscale: 12.75
    origin: {segment: CT, point: [-1.0, 1.5, -2.89]}
    insertion: {segment: UT, point: [-0.75, 0.0, 4.23]}
    note: >-
      FSCALE 12.75 lbf differs from section b's 13.75 lbf; the Table 5 area 1.25 cm^2 gives 27.5
      lbf, i.e. 13.75 lbf per section, so 12.75 may be an OCR or typing error (found while
      transcribing, not in docs/musculature-notes.md; not corrected).
  - muscle: multifidus
    section: b    # upper torso to neck
    table_row: 6
    group: trunk_extensors    # also lateral flexion
    fscale: 13.75
    origin: {segment: UT, point: [-0.75, 1.0, -2.04]}
    insertion: {segment: N, point: [-0.75, 0.0, 2.82]}
  - muscle: interspinales
    section: a    # centre torso to upper torso
    table_row: 7
    group: trunk_extensors
    fscale: 5.5
    origin: {segment: CT, point: [1.0, 0.0, -2.89]}
    insertion: {segment: UT, point: [-0.75, 0.0, 4.23]}
    note: >-
      Origin x = +1.0 in (anterior) where every other posterior trunk muscle has x = -1.0 in:
      possibly a lost minus sign (docs/musculature-notes.md item 3); see correction origin_x_sign.
    corrections:
      - name: origin_x_sign
        reason: >-
          docs/musculature-notes.md item 3: interspinales connect spinous processes (Table 5), which are
          posterior; every other posterior trunk origin on CT has x = -1.0 in, so +1.0 is probably a
          minus sign lost in the OCR. y and z kept as published. The corrected point also lies
          inside the CT ellipsoid (normalised radius 1.06 published, 0.90 corrected).
        origin: {segment: CT, point: [-1.0, 0.0, -2.89]}
  - muscle: interspinales
    section: b    # upper torso to neck
    table_row: 7
    group: trunk_extensors
    fscale: 5.5
    origin: {segment: UT, point: [-0.75, 0.0, -2.04]}
    insertion: {segment: N, point: [-0.75, 0.0, 2.82]}
  - muscle: intertransversarii
    section: a    # centre torso to upper torso
    table_row: 8
    group: trunk_lateral_flexors
    fscale: 2.75
    origin: {segment: CT, point: [-1.0, 1.5, -2.89]}
    insertion: {segment: UT, point: [-0.75, 1.0, 4.23]}
  - muscle: intertransversarii
    section: b    # upper torso to neck
    table_row: 8
    group: trunk_lateral_flexors
    fscale: 2.75
    origin: {segment: UT, point: [-0.75, 1.0, -2.04]}
    insertion: {segment: N, point: [-0.75, 1.0, 2.82]}
  - muscle: external_oblique
    table_row: 9
    group: abdominal_compressors
    fscale: 150.7
    origin: {segment: LT, point: [3.0, 3.52, -3.08]}
    insertion: {segment: CT, point: [0.0, 3.52, 0.31]}
  - muscle: internal_oblique
    table_row: 10
    group: abdominal_compressors
    fscale: 124.95
    origin: {segment: LT, point: [0.0, 3.52, -3.08]}
    insertion: {segment: CT, point: [3.0, 3.52, 0.31]}
  - muscle: rectus_abdominus
    table_row: 11
    group: trunk_flexors
    fscale: 58.52
    origin: {segment: LT, point: [1.0, 0.5, 1.92]}
    insertion: {segment: UT, point: [3.0, 0.5, -4.23]}
  - muscle: quadratus_lumborum
    table_row: 12
    group: trunk_flexors    # Table 5: flexes vertebral column
    fscale: 61.6
    origin: {segment: LT, point: [0.0, 3.52, -3.08]}
    insertion: {segment: CT, point: [-0.75, 1.0, -0.17]}

# Elbow musculature, right side: Freivalds (1988), "Incorporation of active elements into
# the Articulated Total Body model", Appendix E, Table 6 (origins, insertions, FSCALE);
# anatomy, actions and cross-sectional areas from Appendix A, Table 1.
# Transcribed from Freivalds's Tables 6-10, typed from an OCR'd copy of the
# report; every number here is the published one. The points were measured by hand from anatomy
# photographs for a body that may not be the GEBOD 50th-percentile male of bodies/. Suspect values
# (from reading the tables against the report's text and anatomy, and while transcribing) are flagged in `note:`; where
# there is a concrete fix, a named entry under `corrections:` gives it. The published values are the
# default; an experiment may choose a correction by name.
#
# Points: inches in the ATB segment frame (origin at the segment's centre of mass, x forward, y right,
# z down; see bodies/gebod_50th_male.yaml). fscale: FSCALE in lbf; for each muscle the sections' values
# add up to its Table 1 cross-sectional area x 22 lbf/cm^2 (about 100 N/cm^2) to within 0.2 %.
# The loader converts to SI and mirrors every muscle for the left side: y -> -y, R* segments -> L*
# (RUL -> LUL, RLL -> LLL, RF -> LF, RUA -> LUA, RLA -> LLA; LT CT UT N H stay). Muscle ids are
# <muscle>[_<section>]_<r|l>, e.g. biceps_brachii_short_head_r, brachialis_l.
# Each muscle belongs to exactly one functional group; where the report lists several actions, the
# comment on `group:` names the others. Reciprocal inhibition: while a group is voluntarily recruited,
# the commands of its antagonist groups are 0 (their passive forces remain).
region: elbow
table: 6
source: "Freivalds (1988), Incorporation of active elements into the ATB model, Appendix E, Table 6; anatomy and areas Table 1"
units: {length: in, force: lbf, time: s}
side: right
defaults:            # per-file motor-unit defaults; experiments may override per muscle
  variant: freivalds
  ftyp1: 50          # percent Type I motor units
  fmu: 100           # percent motor units recruited
  rectim: 0.1        # s, time to recruit 100 %
  del: 0.0           # s, delay before recruitment
# Actions from Table 1. The GEBOD elbow is a pin and the lower arm (with the hand) is one rigid
# segment, so the model has no pronation/supination degree of freedom: pronator teres and supinator
# act only through their moments about the elbow pin.
groups:              # functional groups; reciprocal inhibition zeroes the antagonists' commands
  - name: elbow_flexors
    action: flexion of forearm
    antagonists: [elbow_extensors]
  - name: elbow_extensors
    action: extension of forearm
    antagonists: [elbow_flexors]
  - name: forearm_pronators
    action: pronation of forearm
    antagonists: [forearm_supinators]
  - name: forearm_supinators
    action: supination of forearm
    antagonists: [forearm_pronators]
muscles:
  - muscle: biceps_brachii
    section: short_head
    table_row: 1
    group: elbow_flexors
    fscale: 35.7
    origin: {segment: UT, point: [1.57, 6.28, -3.24]}
    insertion: {segment: RLA, point: [0.39, 0.0, -6.56]}
    note: >-
      FSCALE: Table 6 gives 35.7 + 42.4 = 78.1 lbf for the two heads (Table 1 area 3.55 cm^2),
      whereas section V.A's arithmetic uses 458 N (4.58 cm^2, 103 lbf). The table is the data, the
      text is the argument (docs/musculature-notes.md item 5).
    corrections:
      - name: insertion_from_report_elbow
        reason: &insertion_from_report_elbow >-
          Moment arms (this project's reading, not the report's numbers). Section V.A puts the biceps
          insertion about 3.5 cm from the elbow, which places the elbow of the report's forearm
          frame at z = -6.56 - 1.38 = -7.94 in; the GEBOD elbow is at z = -7.08 in this frame. With
          the published z the biceps inserts only 1.3 cm distal of the GEBOD elbow and the
          brachialis 0.2 cm proximal of it, so at 90 deg of flexion their moment arms are 4 mm and
          -5 mm (the brachialis would extend the elbow). This correction reads the point relative
          to the report's elbow: z + 0.86 in (biceps 3.5 cm, brachialis 2.0 cm distal of the elbow,
          triceps 1.5 cm proximal at the olecranon).
        insertion: {segment: RLA, point: [0.39, 0.0, -5.7]}
  - muscle: biceps_brachii
    section: long_head
    table_row: 1
    group: elbow_flexors
    fscale: 42.4
    origin: {segment: UT, point: [0.0, 6.28, -2.85]}
    insertion: {segment: RLA, point: [0.39, 0.0, -6.56]}
    note: >-
      FSCALE: Table 6 gives 35.7 + 42.4 = 78.1 lbf for the two heads (Table 1 area 3.55 cm^2),
      whereas section V.A's arithmetic uses 458 N (4.58 cm^2, 103 lbf). The table is the data, the
      text is the argument (docs/musculature-notes.md item 5).
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [0.39, 0.0, -5.7]}
  - muscle: brachialis
    table_row: 2
    group: elbow_flexors
    fscale: 101.86
    origin: {segment: RUA, point: [0.39, 0.0, -2.68]}
    insertion: {segment: RLA, point: [0.39, 0.0, -7.15]}
    note: >-
      Origin z = -2.68 in is 2.5 in below the GEBOD shoulder centre (25 % down the humerus), but the
      brachialis arises from the lower (distal) half of the anterior humerus (Table 1;
      docs/musculature-notes.md item 4); correction origin_distal_half moves it. FSCALE: Table 6 gives
      101.86 lbf (Table 1 area 4.63 cm^2), whereas section V.A's arithmetic uses 690 N (6.9 cm^2,
      155 lbf); the table is the data, the text is the argument (docs/musculature-notes.md item 5). Also:
      the insertion (z = -7.15) is 0.07 in proximal of the GEBOD elbow centre (z = -7.08 in RLA) and
      0.90 in anterior of it, although the coronoid process lies distal to the joint; not corrected.
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [0.39, 0.0, -6.29]}
      - name: origin_distal_half
        reason: >-
          docs/musculature-notes.md item 4 and Table 1 (origin: lower anterior surface of humerus). Basis
          for the new z: in the Holzbaur, Murray & Delp (2005) upper-extremity model (OpenSim
          arm26), the brachialis origin BRA-P1 is 0.1739 m below the glenohumeral centre and the
          elbow 0.2904 m below it, i.e. 59.9 % down the humerus; at the same fraction of the GEBOD
          shoulder-to-elbow span in the RUA frame (z = -5.22 to 5.04 in): z = -5.22 + 0.599 x 10.26
          = 0.92 in. x and y kept as published (anterior surface).
        origin: {segment: RUA, point: [0.39, 0.0, 0.92]}
  - muscle: brachioradialis
    table_row: 3
    group: elbow_flexors
    fscale: 30.14
    origin: {segment: RUA, point: [0.39, 0.39, 3.61]}
    insertion: {segment: RLA, point: [0.0, 0.79, 0.33]}
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [0.0, 0.79, 1.19]}
  - muscle: triceps_brachii
    section: medial_head
    table_row: 4
    group: elbow_extensors
    fscale: 116.9
    origin: {segment: RUA, point: [-0.39, 0.0, -0.72]}
    insertion: {segment: RLA, point: [-0.59, 0.0, -8.53]}
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [-0.59, 0.0, -7.67]}
  - muscle: triceps_brachii
    section: lateral_head
    table_row: 4
    group: elbow_extensors
    fscale: 115.0
    origin: {segment: RUA, point: [-0.39, 0.0, -1.5]}
    insertion: {segment: RLA, point: [-0.59, 0.0, -8.53]}
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [-0.59, 0.0, -7.67]}
  - muscle: triceps_brachii
    section: long_head
    table_row: 4
    group: elbow_extensors
    fscale: 128.4
    origin: {segment: UT, point: [0.0, 6.88, -1.85]}
    insertion: {segment: RLA, point: [-0.59, 0.0, -8.53]}
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [-0.59, 0.0, -7.67]}
  - muscle: anconeus
    table_row: 5
    group: elbow_extensors
    fscale: 20.68
    origin: {segment: RUA, point: [0.0, 1.18, 5.19]}
    insertion: {segment: RLA, point: [0.39, 0.0, -6.94]}
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [0.39, 0.0, -6.08]}
  - muscle: pronator_teres
    table_row: 6
    group: forearm_pronators
    fscale: 35.42
    origin: {segment: RUA, point: [0.39, 0.0, 4.35]}
    insertion: {segment: RLA, point: [0.0, 0.71, -3.81]}
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [0.0, 0.71, -2.95]}
  - muscle: supinator
    table_row: 7
    group: forearm_supinators
    fscale: 38.94
    origin: {segment: RUA, point: [0.0, 1.18, 5.19]}
    insertion: {segment: RLA, point: [0.0, 0.59, -5.94]}
    corrections:
      - name: insertion_from_report_elbow
        reason: *insertion_from_report_elbow
        insertion: {segment: RLA, point: [0.0, 0.59, -5.08]}

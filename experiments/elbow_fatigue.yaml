# Fatigue check (report section IV.D, eqs. 55-56; docs/validation.md, "The elbow studies"): a sustained
# isometric elbow flexion at a fixed fraction of maximum. FMU 90 % recruits units whose area is
# u = 0.00673^0.1 = 0.6065 of the muscle, so f = F/FSCALE = u f_q f_l f_v = 0.6065 x 0.9881 x
# 1.0003 x 1.0057 = 0.6028 (atb muscle-eval --fmu 90 --time 30), and eq. 55 gives an endurance
# time of 1236.5/(60.28 - 15)^0.618 - 72.5 = 44.68 s, counted from when f exceeds 15 % early in
# the 0.09 s recruitment ramp. The force holds until then and decays by eq. 56: to 76.5 % of the
# held force 58.8 s later, to 62.0 % at 150 s, to its floor of 23 % 6.3 min past endurance.
name: elbow_fatigue
description: Sustained isometric flexion at about 61 % of maximum until past endurance
body:
  file: ../bodies/gebod_50th_male.yaml
  segments: [RUA, RLA]
  base: RUA
  base_joint: weld
  locked_joints: [RE]
posture:
  segments:
    RLA: {pitch: 90 deg}
musculature:
  - file: ../muscles/elbow.yaml
    side: right
    include: [brachialis_r, biceps_brachii_long_head_r]
    corrections:
      brachialis_r: insertion_from_report_elbow
      biceps_brachii_long_head_r: insertion_from_report_elbow
muscle_parameters:
  all: {ftyp1: 50, fmu: 90, rectim: 0.1 s, del: 0 s, start_recruited: false}
voluntary_groups: [elbow_flexors]
loading:
  gravity: [0, 0, 1 g]
simulation:
  duration: 150 s
  output_interval: 0.1 s
  integrator: rk_merson
  accuracy: 1.0e-6
metrics:
  - name: brachialis_f_held
    quantity: muscle.brachialis_r.f
    at: 30 s
    reference_note: "not in the report: the held F/FSCALE that eqs. 55-56 take"
  - name: endurance_time_s
    quantity: time
    when: {quantity: muscle.brachialis_r.fatigue_dose, rises_above: 1}
    reference: 44.7
    reference_note: "eq. 55 at f = 0.6028, plus the ramp"
  - name: brachialis_f_104s
    quantity: muscle.brachialis_r.f
    at: 103.6 s
    reference: 0.4611
    reference_note: "eq. 56: 0.6028 x 0.765 (0.981 min past endurance)"
  - name: brachialis_f_150s
    quantity: muscle.brachialis_r.f
    at: 150 s
    reference: 0.3739
    reference_note: "eq. 56: 0.6028 x 0.620 (1.754 min past endurance)"

# GEBOD 50th-percentile adult male with GEBOD's standard joint properties: 15 segments, 14 joints.
#
# Source: the output of the original GEBOD program (Gebodv.exe) for "50TH PERCENTILE ADULT MALE"
# (subject 3 = adult male, weight 50th %ile, stature 50th %ile, standard joints, English units),
# file app/Atb.Core.Tests/fixtures/gebod-50m.ain (commit 01de3b698da7f1b0590691bf2a5136227374386c)
# of the GitHub repository bcn-services/bcns-client-technology-associates-atb; card formats, units and
# field meanings (B.2 segments, B.3 joints, B.4 springs, B.5 damping) from the ATB V.3 Fortran source
# in the same repository. Transcribed from the GEBOD 50th-percentile male data and the ATB
# conventions.
#
# Frames (ATB): each segment frame has its origin at the segment's centre of mass, x forward, y to the
# body's right, z down when standing - except the feet (RF, LF), whose z axis lies along the foot
# (the long ellipsoid axis, 5.323 in) and whose x axis points roughly upward. Joint axes: the joint z
# axis is the flexure reference axis, a pin (knee, elbow) rotates about the joint y axis (lateral).
# Angles are ATB yaw, pitch, roll (z-y-x sequence); a frame pitched +a has its z axis tilted toward +x.
#
# Values are in the ATB English units exactly as published; the loader converts them to SI
# (1 in = 0.0254 m, 1 lbf = 4.4482216 N, mass = weight / g0, angles in rad).
name: gebod_50th_male
description: GEBOD 50th-percentile adult male, standard joints, 15 segments and 14 joints
source: "GEBOD (Gebodv.exe) output for 50TH PERCENTILE ADULT MALE, app/Atb.Core.Tests/fixtures/gebod-50m.ain (commit 01de3b698da7f1b0590691bf2a5136227374386c), GitHub bcn-services/bcns-client-technology-associates-atb; formats from its ATB V.3 source (src/input_bcards.for, src/input_joints.for)"
units: {length: in, force: lbf, time: s, angle: deg}
# derived units: weight in force units (mass = weight/g0), inertia force*time^2*length,
# spring k1 force*length/angle, k2 force*length/angle^2, k3 force*length/angle^3, stop angle,
# viscous force*length*time/angle, coulomb force*length, coulomb_full_velocity angle/time

# B.2 cards. principal_inertia: principal moments about the CG (lbf s^2 in); principal_axes_ypr:
# orientation of the principal axes in the segment frame; the contact ellipsoid's axes are the
# segment axes, its centre is given in the segment frame. Total weight 173.55 lbf (78.72 kg).
segments:
  - name: LT
    number: 1
    description: lower torso (pelvis)
    weight: 24.87
    principal_inertia: [0.9202, 0.8451, 1.0672]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [4.718, 6.942, 4.322], center: [-0.472, 0.000, 0.885]}
  - name: CT
    number: 2
    description: centre torso (abdomen, lumbar spine)
    weight: 5.10
    principal_inertia: [0.1448, 0.0809, 0.2189]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [4.389, 6.092, 3.341], center: [-1.463, 0.000, 0.105]}
  - name: UT
    number: 3
    description: upper torso (thorax)
    weight: 52.87
    principal_inertia: [4.3586, 3.2111, 2.7229]
    principal_axes_ypr: [0, 14.40, 0]    # principal axes pitched 14.4 deg in the segment frame
    contact_ellipsoid: {semi_axes: [4.826, 6.451, 7.122], center: [0.000, 0.000, -0.136]}
  - name: N
    number: 4
    description: neck
    weight: 2.26
    principal_inertia: [0.0154, 0.0185, 0.0231]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [2.402, 2.402, 4.384], center: [-0.480, 0.000, 1.179]}
  - name: H
    number: 5
    description: head
    weight: 9.29
    principal_inertia: [0.1808, 0.2063, 0.1340]
    principal_axes_ypr: [0, 36.00, 0]    # principal axes pitched 36 deg in the segment frame
    contact_ellipsoid: {semi_axes: [3.912, 3.071, 5.683], center: [-2.224, 0.000, -0.346]}
  - name: RUL
    number: 6
    mirror: LUL
    description: right upper leg (thigh)
    weight: 21.03
    principal_inertia: [1.3844, 1.4593, 0.3829]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [3.372, 3.372, 11.729], center: [0.000, -0.327, 0.498]}
  - name: RLL
    number: 7
    mirror: LLL
    description: right lower leg (shank)
    weight: 8.23
    principal_inertia: [0.5118, 0.5196, 0.0600]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [2.329, 2.329, 10.257], center: [0.932, -1.152, 0.923]}
  - name: RF
    number: 8
    mirror: LF
    description: right foot (frame z along the foot, x roughly up)
    weight: 2.06
    principal_inertia: [0.0397, 0.0376, 0.0072]
    principal_axes_ypr: [-4.00, 8.40, -6.1]
    contact_ellipsoid: {semi_axes: [1.390, 1.922, 5.323], center: [-0.016, -0.659, 0.000]}
  - name: LUL
    number: 9
    mirror: RUL
    description: left upper leg (thigh)
    weight: 21.03
    principal_inertia: [1.3844, 1.4593, 0.3829]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [3.372, 3.372, 11.729], center: [0.000, 0.327, 0.498]}
  - name: LLL
    number: 10
    mirror: RLL
    description: left lower leg (shank)
    weight: 8.23
    principal_inertia: [0.5118, 0.5196, 0.0600]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [2.329, 2.329, 10.257], center: [0.932, 1.152, 0.923]}
  - name: LF
    number: 11
    mirror: RF
    description: left foot (frame z along the foot, x roughly up)
    weight: 2.06
    principal_inertia: [0.0397, 0.0376, 0.0072]
    principal_axes_ypr: [4.00, 8.40, 6.1]     # yaw and roll change sign with the mirror
    contact_ellipsoid: {semi_axes: [1.390, 1.922, 5.323], center: [-0.016, 0.659, 0.000]}
  - name: RUA
    number: 12
    mirror: LUA
    description: right upper arm
    weight: 4.21
    principal_inertia: [0.1141, 0.1213, 0.0236]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [1.973, 1.973, 6.602], center: [0.000, -0.220, -0.588]}
  - name: RLA
    number: 13
    mirror: LLA
    description: right lower arm including the hand
    weight: 4.05                          # forearm and hand combined (GEBOD default)
    principal_inertia: [0.2667, 0.2654, 0.0154]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [1.764, 1.764, 8.633], center: [0.000, 0.609, 0.571]}   # y > 0 as published
  - name: LUA
    number: 14
    mirror: RUA
    description: left upper arm
    weight: 4.21
    principal_inertia: [0.1141, 0.1213, 0.0236]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [1.973, 1.973, 6.602], center: [0.000, 0.220, -0.588]}
  - name: LLA
    number: 15
    mirror: RLA
    description: left lower arm including the hand
    weight: 4.05                          # forearm and hand combined (GEBOD default)
    principal_inertia: [0.2667, 0.2654, 0.0154]
    principal_axes_ypr: [0, 0, 0]
    contact_ellipsoid: {semi_axes: [1.764, 1.764, 8.633], center: [0.000, -0.609, 0.571]}

# B.3-B.5 cards. Joint J connects its proximal segment to segment J+1. type: ball = JTYPE 0 (flexure
# and torsion springs), pin = JTYPE 1 (flexure only). The neutral (zero-angle) configuration follows
# from axes_ypr_in_proximal / axes_ypr_in_distal. Springs: free inside the stop angle (k1 = 0),
# T = X (k2 + k3 z) z^2 beyond it (z = angle past the stop, X = 1 loading, energy_dissipation unloading).
joints:
  - name: P
    number: 1
    description: pelvis joint (lower torso - centre torso)
    proximal: LT
    distal: CT
    type: ball
    location_in_proximal: [-1.45, 0.00, -2.24]
    location_in_distal: [-2.39, 0.00, 2.25]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, 5, 0]         # neutral: 5 deg
    flexure: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 20}
    torsion: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 5}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: W
    number: 2
    description: waist joint (centre torso - upper torso)
    proximal: CT
    distal: UT
    type: ball
    location_in_proximal: [-1.76, 0.00, -0.83]
    location_in_distal: [-0.32, 0.00, 6.99]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, 5, 0]         # neutral: 5 deg
    flexure: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 20}
    torsion: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 35}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: NP
    number: 3
    description: neck pivot (upper torso - neck)
    proximal: UT
    distal: N
    type: ball
    location_in_proximal: [-0.27, 0.00, -7.26]
    location_in_distal: [-0.93, 0.00, 1.46]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, 10, 0]        # neutral: 10 deg
    flexure: {k1: 0, k2: 5, k3: 0, energy_dissipation: 0.7, stop: 25}
    torsion: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 35}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: HP
    number: 4
    description: head pivot (neck - head)
    proximal: N
    distal: H
    type: ball
    location_in_proximal: [1.01, 0.00, -2.51]
    location_in_distal: [-0.83, 0.00, 1.93]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, 10, 0]        # neutral: 10 deg
    flexure: {k1: 0, k2: 5, k3: 0, energy_dissipation: 0.7, stop: 25}
    torsion: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 35}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: RH
    number: 5
    description: right hip (lower torso - right upper leg)
    proximal: LT
    distal: RUL
    type: ball
    location_in_proximal: [-0.51, 2.14, 1.52]
    location_in_distal: [-0.32, -1.96, -7.55]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, -45, 0]       # neutral: 45 deg hip flexion; stop cone 70 deg -> -25..115 deg
    flexure: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 70}
    torsion: {k1: 0, k2: 0.8, k3: 0, energy_dissipation: 0.7, stop: 40}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: RK
    number: 6
    description: right knee (right upper leg - right lower leg)
    proximal: RUL
    distal: RLL
    type: pin
    location_in_proximal: [-0.23, 0.38, 9.80]
    location_in_distal: [0.67, -0.58, -6.91]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, 60, 0]        # neutral: 60 deg knee flexion; free range 0..120 deg
    flexure: {k1: 0, k2: 1.8, k3: 0, energy_dissipation: 0.7, stop: 60}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: RA
    number: 7
    description: right ankle (right lower leg - right foot)
    proximal: RLL
    distal: RF
    type: ball
    location_in_proximal: [0.39, -0.76, 9.78]
    location_in_distal: [1.37, -0.33, -2.76]
    axes_ypr_in_proximal: [0, 90, 0]
    axes_ypr_in_distal: [0, 10, 0]        # neutral: foot pitched 80 deg to the shank (foot z forward, 10 deg down)
    flexure: {k1: 0, k2: 7, k3: 0, energy_dissipation: 0.7, stop: 35}
    torsion: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 26}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: LH
    number: 8
    description: left hip (lower torso - left upper leg)
    proximal: LT
    distal: LUL
    type: ball
    location_in_proximal: [-0.51, -2.14, 1.52]
    location_in_distal: [-0.32, 1.96, -7.55]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, -45, 0]       # neutral: 45 deg hip flexion; stop cone 70 deg -> -25..115 deg
    flexure: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 70}
    torsion: {k1: 0, k2: 0.8, k3: 0, energy_dissipation: 0.7, stop: 40}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: LK
    number: 9
    description: left knee (left upper leg - left lower leg)
    proximal: LUL
    distal: LLL
    type: pin
    location_in_proximal: [-0.23, -0.38, 9.80]
    location_in_distal: [0.67, 0.58, -6.91]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, 60, 0]        # neutral: 60 deg knee flexion; free range 0..120 deg
    flexure: {k1: 0, k2: 1.8, k3: 0, energy_dissipation: 0.7, stop: 60}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: LA
    number: 10
    description: left ankle (left lower leg - left foot)
    proximal: LLL
    distal: LF
    type: ball
    location_in_proximal: [0.39, 0.76, 9.78]
    location_in_distal: [1.37, 0.33, -2.76]
    axes_ypr_in_proximal: [0, 90, 0]
    axes_ypr_in_distal: [0, 10, 0]        # neutral: foot pitched 80 deg to the shank (foot z forward, 10 deg down)
    flexure: {k1: 0, k2: 7, k3: 0, energy_dissipation: 0.7, stop: 35}
    torsion: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 26}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: RS
    number: 11
    description: right shoulder (upper torso - right upper arm)
    proximal: UT
    distal: RUA
    type: ball
    location_in_proximal: [-0.96, 6.57, -4.35]
    location_in_distal: [0.52, -0.22, -5.22]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, -4.1, 0]      # neutral: 4.1 deg shoulder flexion
    flexure: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 122.5}
    torsion: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 65}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: RE
    number: 12
    description: right elbow (right upper arm - right lower arm)
    proximal: RUA
    distal: RLA
    type: pin
    location_in_proximal: [-0.64, -0.41, 5.04]
    location_in_distal: [-0.51, 0.30, -7.08]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, -70, 0]       # neutral: 70 deg elbow flexion; free range 0..140 deg
    flexure: {k1: 0, k2: 1.8, k3: 0, energy_dissipation: 0.7, stop: 70}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: LS
    number: 13
    description: left shoulder (upper torso - left upper arm)
    proximal: UT
    distal: LUA
    type: ball
    location_in_proximal: [-0.96, -6.57, -4.35]
    location_in_distal: [0.52, 0.22, -5.22]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, -4.1, 0]      # neutral: 4.1 deg shoulder flexion
    flexure: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 122.5}
    torsion: {k1: 0, k2: 10, k3: 0, energy_dissipation: 0.7, stop: 65}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}
  - name: LE
    number: 14
    description: left elbow (left upper arm - left lower arm)
    proximal: LUA
    distal: LLA
    type: pin
    location_in_proximal: [-0.64, 0.41, 5.04]
    location_in_distal: [-0.51, -0.30, -7.08]
    axes_ypr_in_proximal: [0, 0, 0]
    axes_ypr_in_distal: [0, -70, 0]       # neutral: 70 deg elbow flexion; free range 0..140 deg
    flexure: {k1: 0, k2: 1.8, k3: 0, energy_dissipation: 0.7, stop: 70}
    damping: {viscous: 0.1, coulomb: 0, coulomb_full_velocity: 30}

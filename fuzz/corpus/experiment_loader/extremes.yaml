name: tiny_interval
body:
  inline:
    name: two_blocks
    units: {length: m, force: N, time: s, angle: deg}
    segments:
      - {name: A, number: 1, mass: 1 kg, principal_inertia: [0.01, 0.01, 0.01], principal_axes_ypr: [0, 0, 0],
         contact_ellipsoid: {semi_axes: [0.1, 0.1, 0.1], center: [0, 0, 0]}}
      - {name: B, number: 2, mass: 1 kg, principal_inertia: [0.01, 0.01, 0.01], principal_axes_ypr: [0, 0, 0],
         contact_ellipsoid: {semi_axes: [0.1, 0.1, 0.1], center: [0, 0, 0]}}
    joints:
      - {name: J, number: 1, proximal: A, distal: B, type: pin, location_in_proximal: [0, 0, 0.1],
         location_in_distal: [0, 0, -0.1], axes_ypr_in_proximal: [0, 0, 0], axes_ypr_in_distal: [0, 0, 0],
         flexure: {k1: 0, k2: 0, k3: 0, energy_dissipation: 1, stop: 180}, damping: {viscous: 0, coulomb: 0, coulomb_full_velocity: 1}}

  base: A
simulation: {duration: 1e16 s, output_interval: 1e-300 s}
loading: {gravity: [0, 0, 1e12 g], added_masses: [{name: w, segment: B, point: [0, 0, 0], mass: 1e20 kg}]}

name: joint_centre_muscle
body: {file: ../bodies/gebod_50th_male.yaml, segments: [RUA, RLA], base: RUA}
musculature:
  - file: ../muscles/elbow.yaml
    side: right
    include: []
  - side: right
    inline:
      region: test
      side: right
      units: {length: in, force: lbf, time: s}
      groups: [{name: g}]
      muscles:
        - {muscle: m, group: g, fscale: 10, origin: {segment: RUA, point: [-0.64, -0.41, 5.04]},
           insertion: {segment: RLA, point: [-0.51, 0.30, -7.08]}}
environment:
  functions:
    stiff: {table: [[0, 0], [1, 1e12]], x_unit: m, y_unit: N}
    slip: {constant: 0.3}
  planes: [{name: p, points: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], unit: m}]
  contacts: [{plane: p, segments: [RLA], force: stiff, friction: slip}]
simulation: {duration: 0.01 s, output_interval: 1 ms}

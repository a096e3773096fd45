name: dev_zero_muscles
body: {file: ../bodies/gebod_50th_male.yaml, segments: [RUA, RLA], base: RUA}
posture: {file: /dev/zero}
musculature:
  - {file: /dev/zero, side: right}
  - {file: ../muscles/elbow.yaml, side: both, include: []}

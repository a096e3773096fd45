# lateral_2gy_ablation.yaml per section instead of per group: full, control, and each of the 34
# right neck and trunk sections left out (without-<id>) and alone (only-<id>), 70 cases (about
# 3 min on 2 threads).
# Run: atb sweep experiments/lateral_2gy_ablation_muscles.yaml -o results
name: lateral_2gy_ablation_muscles
description: Each neck and trunk muscle section of the 2 g lateral study left out, and alone
base: lateral_2gy.yaml
design: {kind: ablation, by: muscle, only: true}

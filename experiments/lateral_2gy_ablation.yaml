# Ablation study of the whole-body 2 g lateral run (lateral_2gy.yaml; report VII.A): which of the
# seven right neck and trunk muscle groups decide the upper-torso roll? Cases (16, about 1-2 s
# each): full (all 34 sections), control (the base's control: no muscles), and per group the run
# without it (without-<group>) and with only it (only-<group>). `atb sweep` writes summary.csv and
# ablation.csv (per group and metric: without - full, only - control) and prints the table.
# Run: atb sweep experiments/lateral_2gy_ablation.yaml -o results
# Per section instead of per group: lateral_2gy_ablation_muscles.yaml.
name: lateral_2gy_ablation
description: Each neck and trunk muscle group of the 2 g lateral study left out, and alone
base: lateral_2gy.yaml
design: {kind: ablation, by: group, only: true}

# The reduction study's baseline (docs/reduction.md): the reduced bed of cases/reduced at 106 mm/s,
# 0.2 s at rest and 1 s of shear, analysed over the shear. Every variant of the study is this run
# with one reduction. scripts/reduction_study.sh runs them all.
out: out/reduction/baseline
settle: cases/reduced/settle.toml
scene: cases/reduced/shear_106.toml
lid_speeds: [0.106]
set: {"run.end_time": [1.2]}
analyze: ["--from", "0.2"]
render: false

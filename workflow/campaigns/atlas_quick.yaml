# The atlas's quick variant (docs/atlas.md), for CI: the tiny bed of tests/workflow/ (170
# grains), settled, pre-sheared 0.02 s at 0.1 m/s, then a few variants sheared 0.02 s and
# analysed over 0.005-0.02 s. It proves the machinery, not the bed: a reference row, a variant
# run twice ("paper" and "paper-copy": same scene, so every change must be exactly 0), a DEM step
# with the warning it draws, a DEM step bedshear refuses (the refusal is the row's result), an
# effect switched off and a null variant (the lid 1e-6 faster: the noise floor of the tables).
#   scripts/atlas.sh --quick   (tests/workflow/test_atlas.py, ctest workflow.atlas_quick)
bedshear: build/app/bedshear
out: out/campaigns/atlas_quick
settle:
  - tests/workflow/tiny_settle.toml
  - scene: tests/workflow/tiny_shear.toml
    set: {"domain.lid_velocity": [[0.0, 0.1]], "run.end_time": 0.02}
scene: tests/workflow/tiny_shear.toml
common:
  domain.lid_velocity: [[0.0, 0.1]]
  run.end_time: 0.02
  output.snapshot_interval: 0.001
  output.checkpoint_interval: 0.01
analyze: ["--from", "0.005", "--no-plots", "--quiet"]
render: false
record_failures: true
report: {script: scripts/atlas_report.py, page: atlas.md}
variants:
  - name: paper
    set: {}
    axes: {dem_step: "1e-6 s", ablation: "the base scene's settings"}
    reference: [ablation]
  - {name: paper-copy, set: {}, axes: {ablation: "the same scene again (determinism)"}}
  - {name: dt0.5, set: {run.dt: 5.0e-7, run.coupling_interval: 100},
     axes: {dem_step: "0.5e-6 s"}, reference: [dem_step]}
  - {name: dt5, set: {run.dt: 5.0e-6, run.coupling_interval: 10}, axes: {dem_step: "5e-6 s"}}
  - {name: dt20, set: {run.dt: 2.0e-5, run.coupling_interval: 3}, axes: {dem_step: "2e-5 s"}}
  - {name: novm, set: {effects.virtual_mass: null}, axes: {ablation: "virtual mass off"}}
  - {name: null-lid, noise: true, set: {domain.lid_velocity: [[0.0, 0.1000001]]},
     axes: {ablation: "null: the lid 1e-6 faster"}}

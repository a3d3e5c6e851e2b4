# The reduction study (docs/reduction.md), its second null variant: the baseline's bed and run
# with the lid 1e-6 slower (0.1059999 m/s; perturbed.yaml has it 1e-6 faster). Two null runs
# give two samples of the spread between runs of one bed, the yardstick for the rows that share
# the baseline's bed. The settle stage is the baseline's.
out: out/reduction/perturbed_slower
settle: cases/reduced/settle.toml
scene: cases/reduced/shear_106.toml
lid_speeds: [0.1059999]
set: {"run.end_time": [1.2]}
analyze: ["--from", "0.2"]
render: false

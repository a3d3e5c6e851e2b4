# The reduction study (docs/reduction.md), its null variant: the baseline's bed and run with the
# lid 1e-6 faster (0.1060001 m/s), a change no quantity of the study can resolve. The two
# trajectories part at round-off and then grow apart as any two runs of a granular bed do: what
# this variant "changes" is the spread between runs that the error bars over time within one run
# do not hold, the yardstick for the rows that share the baseline's bed. The settle stage is the
# baseline's.
out: out/reduction/perturbed
settle: cases/reduced/settle.toml
scene: cases/reduced/shear_106.toml
lid_speeds: [0.1060001]
set: {"run.end_time": [1.2]}
analyze: ["--from", "0.2"]
render: false

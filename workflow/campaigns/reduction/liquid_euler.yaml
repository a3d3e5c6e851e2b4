# The reduction study (docs/reduction.md), a model choice rather than a reduction: the baseline's
# bed and run with the liquid advanced by backward Euler (one implicit stage a fluid step, first
# order) instead of ark324 (three implicit stages, third order). The settle stage is the
# baseline's.
out: out/reduction/liquid_euler
settle: cases/reduced/settle.toml
scene: cases/reduced/shear_106.toml
lid_speeds: [0.106]
set: {"run.end_time": [1.2], "effects.fluid.method": ["euler"]}
analyze: ["--from", "0.2"]
render: false

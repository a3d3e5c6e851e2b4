# The reduction study (docs/reduction.md), a model choice rather than a reduction: the baseline's
# bed and run with the Gaussian void-fraction kernel's standard deviation at 0.3 grain diameters
# instead of the default 0.5 (about 20 instead of 55 cell weights a grain at these cells). The
# settle stage is the baseline's.
out: out/reduction/kernel_width
settle: cases/reduced/settle.toml
scene: cases/reduced/shear_106.toml
lid_speeds: [0.106]
set: {"run.end_time": [1.2], "effects.void_fraction.width": [0.3]}
analyze: ["--from", "0.2"]
render: false

# The reduction study (docs/reduction.md), two model choices together: backward Euler for the
# liquid (liquid_euler.yaml) and the Gaussian kernel at 0.3 grain diameters (kernel_width.yaml),
# the pair that brings the paper-size bed's liquid and coupling to a quarter of its grains' time
# (docs/cases.md, "What the model choices would buy"). The settle stage is the baseline's.
out: out/reduction/euler_width
settle: cases/reduced/settle.toml
scene: cases/reduced/shear_106.toml
lid_speeds: [0.106]
set: {"run.end_time": [1.2], "effects.fluid.method": ["euler"],
      "effects.void_fraction.width": [0.3]}
analyze: ["--from", "0.2"]
render: false

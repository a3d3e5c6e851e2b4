# The reduction study (docs/reduction.md): a bed 7 mean diameters deep instead of 10 (0.7 of the
# baseline's solid volume, same mix, large below small), the lid lowered with the bed to keep
# the baseline's film (z_s of this settled bed + 5.74 mm), cells of the baseline's size.
out: out/reduction/depth
settle: cases/reduced/settle.toml
settle_set: {"grains.0.solid_volume": 1.778e-6, "grains.1.solid_volume": 2.667e-6}
scene: cases/reduced/shear_106.toml
lid_speeds: [0.106]
set: {"run.end_time": [1.2], "domain.size": [[0.03, 0.015, 0.0226]],
      "effects.fluid.cells": [[13, 6, 11]]}
analyze: ["--from", "0.2"]
render: false

# The reduction study (docs/reduction.md): the reduction undone in x, a footprint of 60 x 15 mm
# (twice the baseline's in x, twice the grains), same depth, same film, the same cells.
out: out/reduction/footprint
settle: cases/reduced/settle.toml
settle_set: {"domain.size": [0.06, 0.015, 0.07], "grains.0.solid_volume": 5.08e-6,
             "grains.0.region_hi": [0.06, 0.015, 0.027], "grains.1.solid_volume": 7.62e-6,
             "grains.1.region_hi": [0.06, 0.015, 0.07]}
scene: cases/reduced/shear_106.toml
lid_speeds: [0.106]
set: {"run.end_time": [1.2], "domain.size": [[0.06, 0.015, 0.0299]],
      "effects.fluid.cells": [[26, 6, 15]]}
analyze: ["--from", "0.2"]
render: false

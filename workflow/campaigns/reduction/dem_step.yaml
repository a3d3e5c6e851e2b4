# The reduction study (docs/reduction.md): the baseline's bed sheared at twice its DEM step
# (2e-6 s, 16 % of the Rayleigh time of the small grains instead of 8 %), 50 DEM steps per fluid
# step (the baseline's 1e-4 s fluid step). The settle stage is the baseline's.
out: out/reduction/dem_step
settle: cases/reduced/settle.toml
scene: cases/reduced/shear_106.toml
lid_speeds: [0.106]
set: {"run.end_time": [1.2], "run.dt": [2.0e-6], "run.coupling_interval": [50]}
analyze: ["--from", "0.2"]
render: false

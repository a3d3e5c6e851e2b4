# The reduction study (docs/reduction.md): grains ten times softer (E = 46 MPa), settled and
# sheared with the DEM step that the softer contact allows at the baseline's steps per contact
# (Hertz contact time ~ E^(-2/5): 10^0.4 = 2.5 times longer, dt = 2.5e-6 s), 40 DEM steps per
# fluid step (the baseline's 1e-4 s fluid step).
out: out/reduction/stiffness
settle: cases/reduced/settle.toml
settle_set: {"materials.0.youngs_modulus": 4.6e+7, "run.dt": 2.5e-6}
scene: cases/reduced/shear_106.toml
lid_speeds: [0.106]
set: {"run.end_time": [1.2], "materials.0.youngs_modulus": [4.6e+7], "run.dt": [2.5e-6],
      "run.coupling_interval": [40]}
analyze: ["--from", "0.2"]
render: false

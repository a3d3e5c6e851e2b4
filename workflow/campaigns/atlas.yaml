# The accuracy-cost atlas of the bed and the effect ablation (docs/atlas.md): the reduced bed
# (cases/reduced/settle.toml), pre-sheared once at the paper's settings at 106 mm/s (0.2 s at rest
# under the liquid, then 0.5 s of shear: the bedload layer developed), then one run per variant
# from that snapshot, each changing one setting of the paper's, sheared 0.15 s and analysed over
# 0.05-0.15 s (the liquid's spin-up from rest, ~h_f^2 rho/eta = 0.04 s, left out).
#   scripts/atlas.sh [--cores N]            (this file; --quick: atlas_quick.yaml)
# Each variant's `axes` says which tables it is a row of (with the row's label); `reference`
# the tables whose reference (the finest setting) it is. The DEM-step rows keep the paper's fluid
# step, 1e-4 s (coupling interval 1e-4 s / dt); the coupling rows keep dt = 1e-6 s.
bedshear: build/app/bedshear
out: out/campaigns/atlas
settle:
  - cases/reduced/settle.toml
  - scene: cases/reduced/shear_106.toml
    set: {"run.end_time": 0.7, "output.snapshot_interval": 0.1, "output.checkpoint_interval": 0.1}
scene: cases/reduced/shear_106.toml
common:
  domain.lid_velocity: [[0.0, 0.106]]
  run.end_time: 0.15
  output.snapshot_interval: 0.01
  output.checkpoint_interval: 0.05
analyze: ["--from", "0.05", "--no-plots", "--quiet"]
render: false
record_failures: true
report: {script: scripts/atlas_report.py, page: atlas.md}
variants:
  - name: paper
    set: {}
    axes: {dem_step: "1e-6 s (paper)", coupling: "100 (paper)", mesh: "13 x 6 x 15 (paper)",
           integrator: "ark324, fixed (paper)", tensile: "kept (paper)",
           wall: "half_space (paper)", ablation: "paper's settings"}
    reference: [tensile, wall, ablation]
  # DEM step at the paper's fluid step 1e-4 s
  - {name: dt0.5, set: {run.dt: 5.0e-7, run.coupling_interval: 200},
     axes: {dem_step: "0.5e-6 s"}, reference: [dem_step]}
  - {name: dt2, set: {run.dt: 2.0e-6, run.coupling_interval: 50}, axes: {dem_step: "2e-6 s"}}
  - {name: dt2.5, set: {run.dt: 2.5e-6, run.coupling_interval: 40}, axes: {dem_step: "2.5e-6 s"}}
  - {name: dt5, set: {run.dt: 5.0e-6, run.coupling_interval: 20}, axes: {dem_step: "5e-6 s"}}
  # coupling interval at dt = 1e-6 s (fluid step = interval x 1e-6 s)
  - {name: ci10, set: {run.coupling_interval: 10}, axes: {coupling: "10"}, reference: [coupling]}
  - {name: ci50, set: {run.coupling_interval: 50}, axes: {coupling: "50"}}
  - {name: ci200, set: {run.coupling_interval: 200}, axes: {coupling: "200"}}
  # fluid mesh: refinement ratio ~1.5 each way (representative sizes 3.35, 2.26, 1.50 mm)
  - {name: cells9x4x10, set: {effects.fluid.cells: [9, 4, 10]}, axes: {mesh: "9 x 4 x 10"}}
  - {name: cells20x9x22, set: {effects.fluid.cells: [20, 9, 22]}, axes: {mesh: "20 x 9 x 22"},
     reference: [mesh]}
  # fluid integrator
  - {name: euler, set: {effects.fluid.method: "euler"}, axes: {integrator: "euler, fixed"}}
  - {name: adaptive1e-3, set: {effects.fluid.integrator: "adaptive", effects.fluid.rtol: 1.0e-3},
     axes: {integrator: "ark324, adaptive, rtol 1e-3"}}
  - {name: adaptive1e-5, set: {effects.fluid.integrator: "adaptive", effects.fluid.rtol: 1.0e-5},
     axes: {integrator: "ark324, adaptive, rtol 1e-5"}, reference: [integrator]}
  # contact model conventions
  - {name: clipped, set: {effects.contacts.tensile: "clipped", effects.walls.tensile: "clipped"},
     axes: {tensile: "clipped"}}
  - {name: rigidwalls, set: {effects.walls.convention: "rigid"}, axes: {wall: "rigid"}}
  # effect ablation against the paper's settings
  - {name: novm, set: {effects.virtual_mass: null}, axes: {ablation: "virtual mass off"}}
  - {name: noviscous, set: {effects.viscous_force: null}, axes: {ablation: "viscous force off"}}
  - {name: nopressure, set: {effects.pressure_gradient: null},
     axes: {ablation: "pressure gradient off (buoyancy lost)"}}
  # buoyancy kept by gravity reduced to g (1 - rho_f/rho_p) = 9.81 (1 - 931/2500)
  - {name: nopressure-buoyant, set: {effects.pressure_gradient: null,
                                     effects.gravity.g: [0.0, 0.0, -6.156684]},
     axes: {ablation: "pressure gradient off, buoyancy by reduced gravity"}}
  - {name: kochhill, set: {effects.drag.law: "kochhill"}, axes: {ablation: "drag: Koch-Hill"}}
  - {name: gidaspow, set: {effects.drag.law: "gidaspow"}, axes: {ablation: "drag: Gidaspow"}}
  - {name: beetstra, set: {effects.drag.law: "beetstra"}, axes: {ablation: "drag: Beetstra"}}
  - {name: divided, set: {effects.void_fraction.kernel: "divided"},
     axes: {ablation: "kernel: divided"}}
  - {name: centre, set: {effects.void_fraction.kernel: "centre"},
     axes: {ablation: "kernel: centre"}}
  - {name: balachandar, set: {effects.drag.self_induced: "balachandar2019"},
     axes: {ablation: "self-induced correction (Balachandar 2019)"}}
  - {name: lagged, set: {effects.drag.return_flow: "lagged"},
     axes: {ablation: "return flow lagged"}}
  # the null variant: a change no quantity resolves, whose row is the spread between two runs
  # from the same start (the trajectories part at round-off and grow apart)
  - {name: null-lid, noise: true, set: {domain.lid_velocity: [[0.0, 0.1060001]]},
     axes: {ablation: "null: the lid 1e-6 faster"}}

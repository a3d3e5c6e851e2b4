# The reduced campaign (docs/cases.md, "The reduced campaign"): the paper's bed, reduced, at its
# four lid speeds. Each run's scene is a file in cases/reduced; theta_ratio is the paper's
# theta / theta_c for that lid speed, which the campaign's check compares with the measured one.
bedshear: build/app/bedshear
settle: cases/reduced/settle.toml
settled: out/reduced_settle/snapshots/000007.h5
# The analysis window: from the start of shear (the lid starts at 0.2 s).
analyze_from: 0.2
runs:
  "053": {scene: cases/reduced/shear_053.toml, lid: 0.053, theta_ratio: 1.5}
  "071": {scene: cases/reduced/shear_071.toml, lid: 0.071, theta_ratio: 2.0}
  "088": {scene: cases/reduced/shear_088.toml, lid: 0.088, theta_ratio: 2.5}
  "106": {scene: cases/reduced/shear_106.toml, lid: 0.106, theta_ratio: 3.2}
# The paper's theta comes from its film height h_f = 5.3-5.8 mm: +-4.5 % about the middle; the
# check allows that and twice the run's own error bar.
theta_relative_uncertainty: 0.045
page: docs/reduced_campaign.md

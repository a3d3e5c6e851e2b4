# The reduced campaign (docs/cases.md, "The reduced campaign"): the paper's bed, reduced, settled
# once and sheared at the paper's four lid speeds. paper_check.theta_ratio is the paper's
# theta / theta_c for each lid speed, which the campaign's check compares with the measured one.
#   snakemake -s workflow/Snakefile --cores 2        (this campaign is the default)
bedshear: build/app/bedshear
out: out/campaigns/reduced
settle: cases/reduced/settle.toml
scene: cases/reduced/shear_053.toml
lid_speeds: [0.053, 0.071, 0.088, 0.106]
# The analysis window: from the start of shear (the lid starts at 0.2 s).
analyze: ["--from", "0.2"]
paper_check:
  theta_ratio: {0.053: 1.5, 0.071: 2.0, 0.088: 2.5, 0.106: 3.2}
  # The paper's theta comes from its film, h_f = 5.3-5.8 mm, without saying which film goes with
  # which lid speed; theta scales as 1/h_f, so a label can differ from theta at another film of
  # that range by up to 5.8/5.3 - 1 = 9.4 %. The check allows that and twice the run's own error
  # bar, and asks for the run's film to lie in the paper's range.
  theta_relative_uncertainty: 0.094
  film_range: [0.0053, 0.0058]
  page: docs/reduced_campaign.md
# Per run, the paper's Figs. 7 and 8 (rule figures); small copies beside the page, which shows them.
figures: true

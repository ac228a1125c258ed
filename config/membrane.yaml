# The paper's membrane without bending rigidity (R2 = 0) on any preset. The presets and the
# solver's defaults use R2 = 1e-4 from the first compressed step on (docs/model.md; how many
# runs stop without it: docs/failures.md):
#   python3 -m snakemake -j2 sweep --configfile config/failing.yaml config/membrane.yaml
numerics:
  R2: 0.0
  bend_latch: false

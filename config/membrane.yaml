# The paper's membrane without bending rigidity (R2 = 0) on any preset; the presets and the
# solver use R2 = 1e-4 from the first compressed step on (docs/model.md; docs/failures.md:
# without it, 51 of the 108 runs of config/failing.yaml stop):
#   python3 -m snakemake -j2 sweep --configfile config/failing.yaml config/membrane.yaml
numerics:
  R2: 0.0
  bend_latch: false

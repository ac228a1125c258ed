# The paper's membrane without bending rigidity (R2 = 0) on any preset; the presets use
# R2 = 1e-4 from the first compressed step on (docs/failures.md: without it, 51 of the 540
# sweep runs stop):
#   python3 -m snakemake -j2 sweep --configfile config/failing.yaml config/membrane.yaml
numerics:
  R2: 0.0
  bend_latch: false

# Adds a small bending rigidity R2 to any preset (docs/method.md, docs/failures.md):
#   python3 -m snakemake -j2 sweep --configfile config/failing.yaml config/bending.yaml
numerics:
  R2: 1.0e-4

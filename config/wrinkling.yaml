# Add to any preset to run it with no compressive tension (docs/method.md, docs/failures.md):
#   python3 -m snakemake -j2 sweep --configfile config/failing.yaml config/wrinkling.yaml
# The runs go to their own folder (tag _wrinkling) beside the default ones.
numerics:
  wrinkling: true

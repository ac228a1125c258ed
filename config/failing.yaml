# The part of the paper sweep where the membrane is compressed and runs may fail (tack time
# 10, R1 >= 10):
# 108 runs from 18 steady shapes, for docs/failures.md. Use with the paper preset:
#   python3 -m snakemake -j2 sweep --configfile config/failing.yaml
#   python3 -m snakemake -j2 sweep --configfile config/failing.yaml config/wrinkling.yaml
# then python3 benchmarks/failures.py results_failing (every failed run) or --compare.
results_dir: results_failing
sweeps:
  - name: failing
    R1: [10, 100]
    R3: [10, 100]
    T0: [0.01, 0.1, 1]
    A: [5, 10, 20]
    tack_time: [10]
    xi: [-0.2, 0, 0.2]

# Software of every rule, for `snakemake --sdm conda`; the default (no --sdm) uses the
# environment snakemake runs in, where `python3 -m pip install -e ".[pipeline]"` put it.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python>=3.10
  - numpy>=1.24
  - scipy>=1.11
  - numba>=0.58
  - h5py>=3.8
  - matplotlib>=3.7
  - pandas>=2.0
  - pyyaml>=6.0
  - imageio-ffmpeg>=0.4
  - pip
  - pip:
      - -e ../..

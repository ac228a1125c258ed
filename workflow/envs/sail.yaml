# Third-party software of every rule, for `snakemake --sdm conda`; the project itself comes
# from the checkout, which every job has on its PYTHONPATH (common.smk), so the env does not
# depend on where it is built (a shared --conda-prefix). The default (no --sdm) uses the
# environment snakemake runs in, where `python3 -m pip install -e ".[pipeline]"` put it.
# Pinned to the versions the test suite passes with; pyproject.toml gives the lower bounds.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python==3.11.7
  - numpy==2.4.6
  - scipy==1.17.1
  - numba==0.68.1
  - h5py==3.16.0
  - matplotlib==3.11.2
  - pandas==3.1.2
  - pyyaml==6.0.3
  - jsonschema==4.26.0
  - pyarrow==26.0.1
  - imageio-ffmpeg==0.8.2

# Relative tolerances of the golden values (pytest-regressions default_tolerance),
# shared by tests/test_golden.py and `make repro` (tests/support/repro.py).
# The numbers are deterministic on one machine to ~1e-13; these bands allow a
# different BLAS or CPU while catching any change of model, weights or grid.
table4_passive_modes: {rtol: 1.0e-9, atol: 1.0e-12}
table5_passive_rms: {rtol: 1.0e-8, atol: 1.0e-15}
rms_v20: {rtol: 1.0e-6, atol: 1.0e-9}
psd_sample: {rtol: 1.0e-6, atol: 1.0e-30}
bump_peaks: {rtol: 1.0e-5, atol: 1.0e-9}

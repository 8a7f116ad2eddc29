"""Evaluation of the designs: everything a result is computed with.

The frequency engine (``engine``) and the PSDs and RMS on a road (``psd``); the exact covariance (``covariance``)
and what follows from it (``moments``: full-band RMS, the LQ cost, the actuators' cost); the evaluation modes,
tables and sweeps (``evaluation``); the time domain (``simulate``: the bump, RK4; ``eom`` and ``montecarlo``:
the Monte Carlo's two routes; ``intervals``); the paper's tables (``tables``) and a run's road
(``road_tables``); beyond the paper the Padé-order study (``wheelbase``) and the trade-off fronts
(``fronts``); and each pipeline job's tables in one call (``replicate``). Imports the model and control packages.
"""

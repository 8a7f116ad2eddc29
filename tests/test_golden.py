"""Golden values: tables recomputed through the library and compared with reviewed files.

The golden CSVs live in tests/test_golden/ (written with ``pytest --force-regen``
and reviewed before commit). The same files and tolerances are used by
``make repro`` against the pipeline's own tables.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from halfcar.model.criteria import CRITERIA
from halfcar.analysis.evaluation import nominal_results
from halfcar.model.models import passive
from halfcar.analysis.psd import spectra
from halfcar.model.road import EXACT
from halfcar.analysis.simulate import bump_response, peak_table
from halfcar.control.synthesis import design
from halfcar.analysis.tables import table4, table5

TOLERANCES = yaml.safe_load((Path(__file__).parent / "golden_tolerances.yaml").read_text())
SAMPLE_HZ = [0.1, 0.5, 1.0, 1.3, 2.0, 5.0, 10.0, 12.0, 20.0, 30.0]
BUMP_SYSTEMS = ("passive", "sa_ic", "sa_ic_cr_la", "fa_ic", "fa_ic_cr_la")


def test_table4(vehicle, dataframe_regression):
    df = table4(passive(vehicle), vehicle)
    dataframe_regression.check(df, basename="table4_passive_modes", default_tolerance=TOLERANCES["table4_passive_modes"])


def test_table5(case, dataframe_regression):
    dataframe_regression.check(table5(case.at(20.0)), basename="table5_passive_rms", default_tolerance=TOLERANCES["table5_passive_rms"])


def test_rms_v20(case, systems, dataframe_regression):
    df, _ = nominal_results(systems.values(), case.at(20.0), 0.2)
    dataframe_regression.check(df, basename="rms_v20", default_tolerance=TOLERANCES["rms_v20"])


def test_psd_sample(case, dataframe_regression):
    sample = case.replace(omega=2 * np.pi * np.array(SAMPLE_HZ))
    rows = []
    for sid in ("passive", "sa_ic_cr_la", "fa_ic", "fa_ic_crx_la"):
        d = None if sid == "passive" else design(sid, case.at(20.0))
        s = spectra(sample.at(20.0), EXACT, d, 0.2, convergence_tol=None)
        for f, row in zip(SAMPLE_HZ, s.psd):
            rows.append({"system": sid, "f_hz": f, **dict(zip(CRITERIA, row))})
    dataframe_regression.check(pd.DataFrame(rows), basename="psd_sample", default_tolerance=TOLERANCES["psd_sample"])


def test_bump_peaks(case, bump, dataframe_regression):
    responses = []
    for sid in BUMP_SYSTEMS:
        d = None if sid == "passive" else design(sid, case.at(10.0))
        responses.append(bump_response(case.at(10.0), bump, 10.0, d, 0.3))
    dataframe_regression.check(pd.DataFrame(peak_table(responses)), basename="bump_peaks", default_tolerance=TOLERANCES["bump_peaks"])

"""Golden values: tables recomputed through the library and compared with reviewed files.

The golden CSVs live in tests/test_golden/ (written once with
``pytest --force-regen`` and reviewed before commit). The same files and
tolerances are used by ``make repro`` against the pipeline's own tables.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from halfcar.evaluation import rms_table
from halfcar.models import passive
from halfcar.simulate import bump_response, peak_table
from halfcar.frequency import CRITERIA, spectra
from halfcar.synthesis import design
from halfcar.systems import SYSTEMS
from halfcar.tables import table4, table5

TOLERANCES = yaml.safe_load((Path(__file__).parent / "golden_tolerances.yaml").read_text())
SAMPLE_HZ = [0.1, 0.5, 1.0, 1.3, 2.0, 5.0, 10.0, 12.0, 20.0, 30.0]


def test_table4(vehicle, dataframe_regression):
    df = table4(passive(vehicle), vehicle)
    dataframe_regression.check(df, basename="table4_passive_modes", default_tolerance=TOLERANCES["table4_passive_modes"])


def test_table5(vehicle, road, omega, dataframe_regression):
    df = table5(vehicle, road, 20.0, omega)
    dataframe_regression.check(df, basename="table5_passive_rms", default_tolerance=TOLERANCES["table5_passive_rms"])


def test_rms_v20(vehicle, road, weights, omega, dataframe_regression):
    df = rms_table(list(SYSTEMS), vehicle, road, weights, 20.0, 0.2, omega)
    dataframe_regression.check(df, basename="rms_v20", default_tolerance=TOLERANCES["rms_v20"])


def test_psd_sample(vehicle, road, weights, dataframe_regression):
    omega = 2 * np.pi * np.array(SAMPLE_HZ)
    rows = []
    for sid in ("passive", "sa_ic_cr_la", "fa_ic"):
        d = None if sid == "passive" else design(sid, vehicle, road, weights, 20.0, 0.2)
        s = spectra(vehicle, road, 20.0, omega, "exact", d)
        for f, row in zip(SAMPLE_HZ, s.psd):
            rows.append({"system": sid, "f_hz": f, **dict(zip(CRITERIA, row))})
    df = pd.DataFrame(rows)
    dataframe_regression.check(df, basename="psd_sample", default_tolerance=TOLERANCES["psd_sample"])


def test_bump_peaks(vehicle, road, weights, bump, dataframe_regression):
    responses = []
    for sid in ("passive", "sa_ic", "sa_ic_cr_la", "fa_ic", "fa_ic_cr_la"):
        d = None if sid == "passive" else design(sid, vehicle, road, weights, 10.0, 0.3)
        responses.append(bump_response(vehicle, road, bump, 10.0, 3.0, d))
    df = pd.DataFrame(peak_table(responses))
    dataframe_regression.check(df, basename="bump_peaks", default_tolerance=TOLERANCES["bump_peaks"])

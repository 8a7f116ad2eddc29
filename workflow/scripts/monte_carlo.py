"""Time-domain Monte Carlo of every system on a random exact-delay road, against the frequency-domain RMS."""
import pandas as pd

from halfcar.criteria import CRITERIA
from halfcar.evaluation import designs_for
from halfcar.glue.io import write_csv
from halfcar.glue.job import case_of, job
from halfcar.moments import ACTUATORS
from halfcar.montecarlo import MonteCarloSettings, random_road_run
from halfcar.systems import load_systems


def main(sm, log):
    p = sm.params
    case = case_of(sm.input, p)
    settings = MonteCarloSettings(**p.monte_carlo)
    systems = load_systems()
    frequency = pd.read_csv(sm.input.rms)
    frequency = frequency[frequency["mode"] == "exact"].set_index("system")
    designs = designs_for(systems.values(), case, p.speed)
    rows, power = [], []
    for s in systems.values():
        tp = p.preview_time if s.look_ahead else 0.0
        act = tuple(f"act_{k}{i}" for _, i in ACTUATORS for k in ("force", "rate")) if s.controlled else ()
        pairs = tuple((f"act_force{i}", f"act_rate{i}") for _, i in ACTUATORS) if s.controlled else ()
        r = random_road_run(case, p.speed, designs.get(s.id), tp, CRITERIA + act, pairs, settings, stop_on=CRITERIA)
        for c in CRITERIA:
            rows.append({"system": s.id, "criterion": c, "rms_frequency": float(frequency.loc[s.id, c]), "rms_time": r.rms[c],
                         "ci_low": r.ci[c][0], "ci_high": r.ci[c][1], "batches": r.batches, "duration_s": r.duration_s, "dt_s": r.dt})
        for (where, _), pair in zip(ACTUATORS, pairs):
            mean, (low, high) = r.products[pair], r.product_ci[pair]
            square = r.product_square[pair][0]
            power.append({"system": s.id, "actuator": where, "power_mean_W_mc": mean, "ci_low": low, "ci_high": high,
                          "power_rms_W_mc": square ** 0.5})
        log.info("%s: %d batches, %.0f s simulated", s.id, r.batches, r.duration_s)
    write_csv(sm.output.table, pd.DataFrame(rows))
    write_csv(sm.output.actuators, pd.DataFrame(power))


job(snakemake, main)  # noqa: F821

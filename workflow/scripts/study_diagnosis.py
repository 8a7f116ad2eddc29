"""Aggregate the reading search: every failing row's diagnosis, each reading's effect, the rho_R profile, a figure and a report."""
import pandas as pd

from halfcar.evidence.diagnosis import search_results
from halfcar.glue.io import save_figure, write_csv, write_json, write_text
from halfcar.glue.job import job
from halfcar.glue.provenance import provenance
from halfcar.params import read_yaml_document
from halfcar.presentation.figures import FIGURES
from halfcar.presentation.studies import diagnosis_markdown
from halfcar.systems import load_systems


def main(sm, log):
    i, p, out = sm.input, sm.params, sm.output
    verdicts = pd.concat([pd.read_csv(f) for f in i.verdicts], ignore_index=True).rename(columns={"car": "variant"})
    members = pd.concat([pd.read_csv(f) for f in i.cars], ignore_index=True).drop(columns="car")
    results = search_results(verdicts, members, read_yaml_document(i.claims, "claims"), read_yaml_document(i.ambiguities, "ambiguity register"),
                             i.ambiguities, {**p, **{k: i[k] for k in ("vehicle", "road", "weights")}}, load_systems())
    for key in ("diagnosis", "effects", "profile", "joint", "variants", "verdicts"):
        write_csv(out[key], results[key], allow_missing=True)
    title = f"Reading search: the verdict of each slow-active claim against the slow-active rho_R ({p.name})"
    save_figure(FIGURES["rho_r_profile"]({"rho_r_profile": results["profile"]}, [], {"title": title, "rho_in_use": results["summary"]["rho_in_use"]}),
                [out.png, out.pdf])
    record = provenance(f"study {p.name}", {"study": i.study, **{k: i[k] for k in p.data_keys}}, p.settings, p.git)
    write_json(out.provenance, record)
    write_text(out.md, diagnosis_markdown(p.name, results, record))
    log.info("%s", results["summary"])


job(snakemake, main)  # noqa: F821

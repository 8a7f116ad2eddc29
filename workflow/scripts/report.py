"""Render report/report.md and report/report.tex from the generated tables."""
from halfcar.io import write_text
from halfcar.pipeline import job
from halfcar.report import load_context, render


def main(sm, log):
    paths = {k: sm.input[k] for k in sm.params.tables}
    settings = {k: sm.params[k] for k in ("speed", "preview_time", "band_hz", "n_freq", "bump_speed", "bump_preview_time")}
    context = load_context(paths, settings)
    write_text(sm.output.md, render(sm.input.md_template, context, "md"))
    write_text(sm.output.tex, render(sm.input.tex_template, context, "tex"))
    log.info("claims %s", context["counts"])


job(snakemake, main)  # noqa: F821

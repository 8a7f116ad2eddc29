"""What makes a job rerun when a setting it reads changes: its settings record.

Snakemake's params trigger would do it, but it imports pandas (0.15-0.2 s) in every run as soon as any job
has params, to check for DataFrames: a fifth of a no-op. The local profile turns that trigger off
(``rerun-triggers``), and each rule names instead, among its inputs, a small JSON file of its settings (its
params without those derived from wildcards): ``<digest>.json``, named by its content alone, under
``.snakemake/halfcar/settings`` (path ``settings_records``: beside Snakemake's own records, not among the
outputs). A changed setting is a new file name, so the rule's set of inputs changes and Snakemake's input
trigger reruns exactly the rules that read the setting. The file is written once, atomically, and dated
1970 (mtime 0), so that writing it, or writing it again after a clean, never reruns a job by its time.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any, Mapping

from .io import atomic_path

DIGEST_CHARACTERS = 16


def settings_text(params: Mapping[str, Any]) -> str:
    """The settings of ``params`` as canonical JSON: keys sorted, the callables (derived from wildcards) left out."""
    static = {key: value for key, value in params.items() if not callable(value)}
    return json.dumps(static, sort_keys=True, default=str, separators=(",", ":")) + "\n"


def settings_record(folder: str | Path, params: Mapping[str, Any]) -> str:
    """The settings record of ``params`` in ``folder``, written if it is not there yet; its path. Rules with the same
    settings share one: what reruns a rule is its own set of inputs changing."""
    text = settings_text(params)
    digest = hashlib.sha256(text.encode()).hexdigest()[:DIGEST_CHARACTERS]
    path = Path(folder) / f"{digest}.json"
    if not path.is_file():
        with atomic_path(path) as tmp:  # two runs parsing at once write the same bytes
            tmp.write_text(text)
            os.utime(tmp, (0, 0))
    return str(path)

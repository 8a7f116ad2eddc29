"""The README's two commands come first, its Python example runs as written, and every file it names exists."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_readme_opens_with_the_two_commands():
    first_block = re.search(r"```\n(.*?)```", README, re.S).group(1).splitlines()
    assert first_block[0].startswith("make ") or first_block[0] == "make"
    assert first_block[1].startswith("make test")


def test_python_example_runs(monkeypatch, capsys):
    blocks = re.findall(r"```python\n(.*?)```", README, re.S)
    assert blocks, "README has no python example"
    monkeypatch.chdir(ROOT)
    for code in blocks:
        exec(compile(code, "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert "body_heave" in out and "rad/s" in out and " g" in out


def test_paths_the_readme_names_exist():
    for path in re.findall(r"`((?:data|src|workflow|tests|report)/[\w./-]+?\.(?:yaml|py|csv|txt))`", README):
        if "<" in path or "my_" in path or path.startswith("report/"):
            continue
        assert (ROOT / path).exists(), path


def test_every_reference_to_the_design_notes_points_at_a_file_in_the_repository():
    for path in [p for p in ROOT.rglob("*") if p.is_file() and p.suffix in (".py", ".yaml", ".md", ".j2", ".smk", ".rst")
                 and ".venv" not in p.parts and ".git" not in p.parts and "data/derived" not in str(p)]:
        if path.name == "test_readme.py":
            continue
        assert "DESIGN.md" not in path.read_text(errors="ignore"), path

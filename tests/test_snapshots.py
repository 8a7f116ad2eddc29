"""Tracked snapshots (halfcar.glue.snapshots): made from a clean tree only, and marked stale when an input changed."""

from __future__ import annotations

import json
import subprocess

import pytest

from halfcar.glue.provenance import sha256
from halfcar.glue.snapshots import describe, dirty_files, make, status, statuses


def git(root, *args):
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=root, check=True, capture_output=True)


@pytest.fixture()
def repo(tmp_path):
    (tmp_path / "data").mkdir()
    (tmp_path / "data/car.yaml").write_text("m: 505.1\n")
    git(tmp_path, "init", "-q")
    git(tmp_path, "add", ".")
    git(tmp_path, "commit", "-q", "-m", "data")
    return tmp_path


def snapshot(root, dirty=False):
    folder = root / "report/snapshots/study_x"
    folder.mkdir(parents=True)
    record = {"data_files": {"vehicle": {"path": "data/car.yaml", "sha256": sha256(root / "data/car.yaml")}},
              "git": {"commit": "abc1234def", "dirty": dirty}}
    (folder / "provenance.json").write_text(json.dumps(record))
    return folder


def test_a_snapshot_of_today_s_inputs_is_current_and_a_changed_input_makes_it_stale(repo):
    folder = snapshot(repo)
    assert status(folder, repo)["current"] and "clean tree" in describe(status(folder, repo))
    (repo / "data/car.yaml").write_text("m: 600.0\n")
    s = status(folder, repo)
    assert not s["current"] and s["changed"] == ["vehicle"]
    assert describe(s).startswith("STALE") and "vehicle" in describe(s)
    (repo / "data/car.yaml").unlink()
    assert status(folder, repo)["missing"] == ["vehicle"]
    assert [x["name"] for x in statuses(repo)] == ["study_x"]


def test_a_snapshot_made_from_a_dirty_tree_is_stale(repo):
    assert not status(snapshot(repo, dirty=True), repo)["current"]


def test_make_refuses_a_dirty_tree(repo):
    (repo / "data/car.yaml").write_text("m: 1.0\n")
    (repo / "data/new.yaml").write_text("x: 1\n")
    assert dirty_files(repo) == ["data/car.yaml", "data/new.yaml"]
    with pytest.raises(SystemExit, match="clean commit.*data/car.yaml, data/new.yaml"):
        make("x", root=repo)
    assert not (repo / "report").exists()  # nothing ran, nothing was copied


def test_the_tracked_snapshots_record_where_they_come_from():
    from conftest import ROOT

    for s in statuses(ROOT):
        assert s["commit"], s["name"]  # every tracked snapshot names the commit that reproduces it


def test_an_edited_data_file_is_named_staged_or_not_and_a_reverted_one_is_not(repo, tmp_path_factory):
    from halfcar.glue.provenance import edited_files
    from halfcar.glue.reporting import edited_label

    car = repo / "data/car.yaml"
    assert edited_files(repo, ["data/car.yaml"]) == []
    car.write_text("m: 505.2\n")
    assert edited_files(repo, ["data/car.yaml"]) == ["data/car.yaml"]
    assert edited_label({"edited": edited_files(repo, ["data/car.yaml"])}) == "modified: car.yaml"
    git(repo, "add", "data/car.yaml")  # staged, not committed: still not the commit's data
    assert edited_files(repo, ["data/car.yaml"]) == ["data/car.yaml"]
    git(repo, "commit", "-q", "-m", "new car")  # committed: the commit's data now
    assert edited_files(repo, ["data/car.yaml"]) == [] and edited_label({"edited": []}) == ""
    assert edited_files(tmp_path_factory.mktemp("no_git"), ["data/car.yaml"]) == []  # not a git checkout: nothing known

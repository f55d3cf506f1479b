"""`verletbox report --collisions SCENE`: the collision sweep on a user's scene, alone."""
import csv

import verletbox as vb


def test_report_collisions_on_a_users_scene(tmp_path, cli, scene_path):
    out = tmp_path / "rep"
    r = cli("report", "--quick", "--collisions", scene_path("galton.toml"), "--out", out)
    assert r.returncode == 0
    md = (out / "index.md").read_text()
    assert "## Collisions" in md and "galton.toml" in md and "586 circles" in md
    assert "## Work" not in md and not (out / "orders.csv").exists()
    rows = list(csv.DictReader((out / "collisions.csv").open()))
    engines = {row["engine"] for row in rows}
    assert engines == {"verletbox", "box2d"}
    # --quick: substeps {1, 4, 16} x passes {1, 4}, the three substep counts again with warm_start,
    # Box2D at 4 and 16 iterations
    assert len(rows) == 3 * 2 + 3 + 2
    assert sorted(int(row["substeps"]) for row in rows if row["warm_start"] == "1") == [1, 4, 16]
    assert vb.read_png(out / "plots" / "collisions_overlap.png").shape[1] == 1000


def test_report_collisions_refuses_what_box2d_cannot_run(tmp_path, cli, scene_path):
    r = cli("report", "--quick", "--collisions", scene_path("pendulum_90.toml"), "--out", tmp_path / "p", check=False)
    assert r.returncode == 2 and "pendulum" in r.stderr
    assert not (tmp_path / "p").exists()

"""The Python module against the command line (the same library underneath, so the same bits)
and against what its README promises."""
import json

import numpy as np
import pytest

import verletbox as vb


# The module steps the same World as `verletbox run`: the same final state to the last bit.
@pytest.mark.parametrize("name, duration", [("chain.toml", None), ("spring.toml", None), ("galton.toml", 2.0)])
def test_state_hash_equals_the_cli(scene_path, cli, name, duration):
    scene = vb.load_scene(scene_path(name))
    args = ["run", scene_path(name), "--summary-json", "-", "--quiet"]
    if duration is not None:
        scene.duration = duration
        args += ["--duration", duration]
    world = vb.World(scene, threads=2)
    world.step(scene.steps)
    summary = json.loads(cli(*args).stdout)
    assert world.state_hash() == summary["state_hash"]
    assert world.steps_taken == summary["steps"]


# Exercise 3 frame by frame, printed as the CLI prints its state CSV: the same text.
def test_exercise3_trajectory_equals_the_cli_csv(scene_path, cli, tmp_path):
    csv = tmp_path / "e3.csv"
    cli("run", scene_path("exercise3.toml"), "--state-csv", csv, "--quiet")
    scene = vb.load_scene(scene_path("exercise3.toml"))
    world = vb.World(scene)
    lines = ["t,id,x,y,vx,vy"]
    for frame in range(scene.steps // scene.substeps + 1):
        if frame:
            world.step(scene.substeps)
        x, v = world.positions, world.velocities
        for i in range(len(world)):
            lines.append(",".join(f"{q:.15g}" for q in (world.time,)) + f",{i}," +
                         ",".join(f"{q:.15g}" for q in (x[i, 0], x[i, 1], v[i, 0], v[i, 1])))
    assert csv.read_text().splitlines() == lines


def diff_json(cli, a, b, *extra):
    out = cli("diff", a, b, "--json", *extra, check=False)
    assert out.returncode in (0, 1), out.stderr
    return json.loads(out.stdout)


def expect_same_counts(result, expected):
    assert result.mismatched == expected["mismatched"]
    assert result.antialiased == expected["antialiased"]
    assert result.max_channel_delta == expected["max_channel_delta"]
    assert result.ratio == pytest.approx(expected["ratio"], rel=1e-12)


# The diff counts of the module are those of `verletbox diff --json`, on two rendered frames
# (the Galton board half a second apart) and on a generated translucent pair.
def test_diff_counts_equal_the_cli(scene_path, cli, tmp_path):
    scene = vb.load_scene(scene_path("galton.toml"))
    world = vb.World(scene)
    world.step(120)
    a = vb.render(world, size=(240, 320))
    world.step(30)
    b = vb.render(world, size=(240, 320))
    vb.write_png(a, tmp_path / "a.png")
    vb.write_png(b, tmp_path / "b.png")
    result = vb.diff(a, b)
    assert result.mismatched > 50  # the balls moved: the pair differs
    expect_same_counts(result, diff_json(cli, tmp_path / "a.png", tmp_path / "b.png"))
    expect_same_counts(vb.diff(str(tmp_path / "a.png"), str(tmp_path / "b.png")), diff_json(
        cli, tmp_path / "a.png", tmp_path / "b.png"))

    rng = np.random.default_rng(7)
    c = rng.integers(0, 256, size=(64, 48, 4), dtype=np.uint8)
    c[..., 3] = rng.integers(0, 128, size=(64, 48), dtype=np.uint8)  # translucent
    d = c.copy()
    d[10:20, 5:30, :3] //= 2
    vb.write_png(c, tmp_path / "c.png")
    vb.write_png(d, tmp_path / "d.png")
    for extra in ([], ["--include-aa"], ["--threshold", "0.05"]):
        kw = {"include_aa": "--include-aa" in extra, "threshold": float(extra[1]) if "--threshold" in extra else 0.1}
        expect_same_counts(vb.diff(c, d, **kw), diff_json(cli, tmp_path / "c.png", tmp_path / "d.png", *extra))


def test_scene_error_carries_the_location():
    with pytest.raises(vb.SceneError) as e:
        vb.scene_from_toml("[time]\nh = 0.01\nduration = 1.0\n\n[[particles]]\npos = [0.0, 0.0]\nmass = -3\n",
                           "bad.toml")
    assert (e.value.file, e.value.line, e.value.key) == ("bad.toml", 7, "particles[0].mass")
    assert e.value.column > 0
    assert str(e.value).startswith("bad.toml:7:")
    with pytest.raises(vb.SceneError):
        vb.load_scene("no/such/scene.toml")


@pytest.mark.parametrize("call", [
    lambda s: vb.World(s, threads=0),
    lambda s: vb.World(s).step(-1),
    lambda s: vb.render(s, size=(0, 10)),
    lambda s: vb.render(s, backend="vulkan"),
    lambda s: vb.render(42),
    lambda s: vb.diff(np.zeros((4, 4, 4), np.uint8), np.zeros((4, 5, 4), np.uint8)),
    lambda s: vb.diff(np.zeros((4, 4, 4), np.uint8), np.zeros((4, 4, 4), np.uint8), threshold=2.0),
    lambda s: vb.diff(np.zeros((4, 4, 3), np.uint8), np.zeros((4, 4, 3), np.uint8)),
    lambda s: vb.write_png(np.zeros((4, 4), np.uint8), "x.png"),
    lambda s: setattr(vb.WorldDef(), "method", "magic"),
    lambda s: vb.WorldDef().set_particles(np.zeros((3, 3))),
    lambda s: vb.WorldDef().set_particles(np.zeros((3, 2)), radii=np.ones(2)),
])
def test_bad_arguments_raise_value_error(scene_path, call):
    with pytest.raises(ValueError):
        call(vb.load_scene(scene_path("drop.toml")))


def test_a_definition_it_cannot_run_raises_value_error():
    d = vb.WorldDef()
    d.set_particles(np.array([[1.0, 1.0]]), masses=np.array([-1.0]))
    with pytest.raises(ValueError, match="mass"):
        vb.World(d)


# Positions, masses and radii are read-only views of the world (they follow it as it steps,
# and cannot be written); velocities are copies.
def test_views_and_copies(scene_path):
    world = vb.World(vb.load_scene(scene_path("drop.toml")))
    x = world.positions
    y0 = x[0, 1]
    world.step(10)
    assert x[0, 1] < y0  # the same memory: the view moved with the world
    for view in (world.positions, world.masses, world.radii):
        assert not view.flags.writeable
        with pytest.raises(ValueError):
            view[0] = 1.0
    v = world.velocities
    v[0, 1] = 123.0
    assert world.velocities[0, 1] != 123.0
    # A pile large enough for the solver to reorder its own arrays as it goes (every 64 sorts,
    # from 50,000 circles on): the view still follows the world.
    pile = vb.World(vb.load_scene(scene_path("pile_100k.toml")), threads=2)
    x = pile.positions
    start = np.array(x)
    pile.step(600)
    assert np.array_equal(x, pile.positions) and not np.array_equal(x, start)


# A world made in code, without TOML, through WorldDef: a ball falls g t²/2 (velocity Verlet is
# exact on constant acceleration; h = 1/64 keeps every number a short binary fraction).
# The separation before the first step, as the CLI's summary reports it: 400 circles that cannot
# fit in their window stop at the cap of 1,024 passes; a progress callback is told each pass.
def test_initial_separation_equals_the_cli(cli, tmp_path):
    path = tmp_path / "jam.toml"
    path.write_text("name = 'jam'\n[world]\nwidth = 12.0\nheight = 12.0\n[time]\nfps = 60\nsubsteps = 8\n"
                    "duration = 0.05\n[[particles]]\nkind = 'random'\ncount = 400\nseed = 3\nmin = [5.0, 5.0]\n"
                    "max = [7.0, 7.0]\nradius = 0.5\n[collisions]\n")
    sep = vb.World(vb.load_scene(str(path))).initial_separation()
    summary = json.loads(cli("run", path, "--summary-json", "-", "--quiet").stdout)
    assert sep == {"passes": 1024, "cap": 1024, "stopped_at_cap": True}
    assert summary["separation_passes"] == sep["passes"]
    assert summary["separation_stopped_at_cap"] is True
    told = []
    world = vb.World(vb.load_scene(str(path)), separation_progress=lambda passes, cap: told.append((passes, cap)))
    assert told == [(k, 1024) for k in range(1, 1025)]  # after every pass, with the cap
    assert world.state_hash() == vb.World(vb.load_scene(str(path))).state_hash()  # and changing nothing
    def stop_at_ten(passes, cap):
        if passes == 10:
            raise KeyboardInterrupt  # what Ctrl-C in the callback does: the separation ends there
    with pytest.raises(KeyboardInterrupt):
        vb.World(vb.load_scene(str(path)), threads=2, separation_progress=stop_at_ten)


def test_world_from_arrays_follows_the_closed_form():
    d = vb.WorldDef()
    d.width, d.height, d.h = 10.0, 10.0, 1.0 / 64
    d.method = "velocity-verlet"
    d.gravity = (0.0, -8.0)
    d.set_particles(np.array([[1.0, 9.0], [2.0, 9.0]]), velocities=np.array([[1.0, 0.0], [0.0, 0.0]]))
    world = vb.World(d)
    world.step(64)
    assert world.time == 1.0
    np.testing.assert_array_equal(world.positions, [[2.0, 5.0], [2.0, 5.0]])
    np.testing.assert_array_equal(world.velocities, [[1.0, -8.0], [0.0, -8.0]])


def test_render_shows_the_scene(scene_path):
    scene = vb.load_scene(scene_path("head_on.toml"))
    image = vb.render(scene, size=(250, 100))
    assert image.shape == (100, 250, 4) and image.dtype == np.uint8
    background = image[0, 0]
    lit = np.any(image[..., :3] != background[:3], axis=2)
    assert 200 < lit.sum() < 250 * 100 // 2  # two circles, not an empty or a full frame
    for backend in vb.gl_backends:
        np.testing.assert_array_equal(vb.render(scene, size=(250, 100), backend=backend), image)


# compare() gives the numbers of `verletbox compare --json`: the same, but for wall times.
def test_compare_returns_the_table_numbers(scene_path, cli, tmp_path):
    scene = vb.load_scene(scene_path("drop.toml"))
    result = vb.compare(scene)
    cli("compare", scene_path("drop.toml"), "--json", tmp_path / "c.json", "--threads", 1)
    expected = json.loads((tmp_path / "c.json").read_text())
    for side in ("verletbox", "box2d"):
        result[side].pop("wall_time_s")
        expected[side].pop("wall_time_s")
    assert result == expected
    assert result["verletbox"]["first_contact_s"] > 0  # the ball reached the floor


# step(n) releases the GIL: another Python thread runs while the world steps. With the GIL held
# no Python code of the main thread could run between the worker's two timestamps.
def test_step_releases_the_gil(scene_path):
    import threading
    import time
    world = vb.World(vb.load_scene(scene_path("pile_5k.toml")))
    span = {}

    def work():
        span["start"] = time.perf_counter()
        world.step(240)
        span["end"] = time.perf_counter()

    t = threading.Thread(target=work)
    stamps = []
    t.start()
    while t.is_alive():
        stamps.append(time.perf_counter())
    t.join()
    inside = [s for s in stamps if span["start"] < s < span["end"]]
    assert len(inside) > 10, f"{len(stamps)} stamps, none while stepping ({span})"


# `warm_start` reaches the solver through the module: the hexagonal pyramid placed touching
# stays exactly where it was put with it (docs/physics.md "Contacts"), and sinks by about a
# millimetre (1.13 mm over its 10 s) in its first second without it.
def test_warm_start_keeps_the_pyramid_at_rest(scene_path):
    scene = vb.load_scene(scene_path("rest_pyramid.toml"))
    assert scene.collisions.warm_start
    moved = {}
    for warm in (True, False):
        collisions = scene.collisions  # a copy: set it back
        collisions.warm_start = warm
        scene.collisions = collisions
        world = vb.World(scene)
        start = np.array(world.positions)
        world.step(scene.substeps * 60)
        moved[warm] = float(np.max(np.hypot(*(np.array(world.positions) - start).T)))
    assert moved[True] <= 1e-6
    assert moved[False] > 1e-4


# The kernels: the hot loops on baseline x86-64 give the state the best instruction set gives,
# bit for bit (verletbox/kernels.h); the choice is named, and a bad name is a ValueError.
def test_kernels_change_speed_only(scene_path):
    best = vb.best_kernels()
    assert best in ("baseline", "x86-64-v3")
    assert vb.kernels() == best
    scene = vb.load_scene(scene_path("galton.toml"))
    hashes = {}
    try:
        for name in ("baseline", best):
            vb.use_kernels(name)
            assert vb.kernels() == name
            world = vb.World(scene, threads=2)
            world.step(scene.substeps * 60)
            hashes[name] = world.state_hash()
    finally:
        vb.use_kernels(best)
    assert hashes["baseline"] == hashes[best]
    with pytest.raises(ValueError):
        vb.use_kernels("avx9")
    if best == "baseline":
        with pytest.raises(ValueError):
            vb.use_kernels("x86-64-v3")


# Scene.set_substeps(n): n steps a frame over the same frames, the state of the scene file
# written with `substeps = n` to the last bit; the frames keep their interval.
def test_set_substeps_runs_the_scene_at_that_step(scene_path, tmp_path):
    text = open(scene_path("pile_400.toml")).read()
    assert "\nsubsteps" not in text  # the default 8
    four = tmp_path / "pile_400_4.toml"
    four.write_text(text.replace("[time]\n", "[time]\nsubsteps = 4\n", 1))
    scene = vb.load_scene(scene_path("pile_400.toml"))
    interval, h = scene.frame_interval, scene.h
    scene.set_substeps(4)
    assert scene.substeps == 4
    assert scene.frame_interval == pytest.approx(interval, rel=1e-15)
    assert scene.h == pytest.approx(2 * h, rel=1e-15)
    hashes = []
    for s in (scene, vb.load_scene(str(four))):
        world = vb.World(s, threads=2)
        world.step(30 * s.substeps)
        hashes.append(world.state_hash())
    assert hashes[0] == hashes[1]
    with pytest.raises(ValueError):
        scene.set_substeps(0)

"""Model and Controller access, simulate() against `bioloco simulate`."""
import math
import re
import shutil

import numpy as np
import pytest

import bioloco
from conftest import CONTROLLER, MODEL, read_summary_yaml, run_cli


def test_model_reads_bodies_coordinates_and_muscles():
    m = bioloco.Model(MODEL)
    assert m.name == "gh2010_walker" and m.total_mass_kg == pytest.approx(80.0)
    assert "HAT" in m.bodies or len(m.bodies) > 3
    assert all(b.mass_kg >= 0 for b in m.bodies.values())
    assert "hip_r" in m.coordinates and m.coordinates["hip_r"].rotational
    assert len(m.muscles) == 16 and "SOL_r" in m.muscles and list(m.muscles)[0] == "SOL_r"
    sol = m.muscles["SOL_r"]
    assert sol.max_isometric_force_N == sol.max_isometric_force > 0 and sol.joints == ["ankle"]


def test_unknown_muscle_is_a_key_error_with_a_suggestion():
    m = bioloco.Model(MODEL)
    with pytest.raises(KeyError, match=r"no MTU 'SOLL_r' \(did you mean 'SOL_r'\?\)"):
        m.muscles["SOLL_r"]


def test_a_refused_muscle_value_is_an_input_error():
    m = bioloco.Model(MODEL)
    with pytest.raises(bioloco.InputError, match="SOL_r.*max_isometric_force_N"):
        m.muscles["SOL_r"].max_isometric_force_N = -1
    assert issubclass(bioloco.InputError, ValueError)


def test_a_weaker_soleus_changes_the_gait_of_one_leg_only():
    c = bioloco.Controller.load(CONTROLLER)
    m = bioloco.Model(MODEL)
    base = bioloco.simulate(m, c, duration=2)
    m.muscles["SOL_r"].max_isometric_force *= 0.25
    assert m.muscles["SOL_r"].max_isometric_force_N == pytest.approx(0.25 * m.muscles["SOL_l"].max_isometric_force_N)
    weak = bioloco.simulate(m, c, duration=2)
    assert weak.summary["distance_m"] != base.summary["distance_m"]
    f_base, f_weak = base.timeseries["SOL_r_F_N"], weak.timeseries["SOL_r_F_N"]
    assert f_weak.max() < 0.5 * f_base.max()


def test_controller_parameters_by_paper_name_and_saved_with_provenance(tmp_path):
    c = bioloco.Controller.load(CONTROLLER)
    assert c.is_reflex and c.full_name("G_SOL") == "stance.G_SOL" and c["G_SOL"] == c["stance.G_SOL"]
    assert c.full_name("G_TA (swing)") == "swing.G_TA"
    c["G_SOL"] = 1.5
    with pytest.raises(bioloco.InputError, match="outside"):
        c["G_SOL"] = 1e9
    with pytest.raises(KeyError, match="did you mean"):
        c["G_SOLL"]
    path = tmp_path / "edited.yaml"
    c.save(str(path), provenance={"why": "test", "changed": {"stance.G_SOL": 1.5}})
    text = path.read_text()
    assert "provenance:" in text and "derived_from" in text and 'why: "test"' in text
    back = bioloco.Controller.load(str(path))
    assert [back[k] for k in back.keys()] == [c[k] for k in c.keys()]
    composition = bioloco.Controller.load("models/controllers/stand_pd.yaml")
    assert not composition.is_reflex
    with pytest.raises(KeyError, match="composition"):
        composition["G_SOL"]


def test_simulate_gives_the_summary_and_time_series_of_bioloco_simulate(tmp_path):
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    run_cli("simulate", MODEL, "--controller", CONTROLLER, "--duration", 3, "--out", cli_dir)
    r = bioloco.simulate(bioloco.Model(MODEL), bioloco.Controller.load(CONTROLLER), duration=3)
    assert not py_dir.exists()  # written only when asked
    cli = read_summary_yaml(cli_dir / "summary.yaml")
    compared = 0
    for key, value in r.summary.items():
        if key in ("wall_time_s", "real_time_factor"):
            continue
        if isinstance(value, bool):
            assert cli[key] == str(value).lower(), key
        elif isinstance(value, (int, float)):
            # summary.yaml holds 10 significant digits: the module's full-precision number, rounded so, is the
            # CLI's to 1e-12.
            assert float(f"{value:.10g}") == pytest.approx(cli[key], rel=1e-12, abs=1e-12), key
            compared += 1
        else:
            assert cli[key] == value, key
    assert compared >= 15
    r.save(py_dir)  # str or os.PathLike, as every path argument
    strip = lambda p: [l for l in p.read_text().splitlines() if not l.startswith(("wall_time_s", "real_time_factor"))]
    assert strip(py_dir / "summary.yaml") == strip(cli_dir / "summary.yaml")
    assert (py_dir / "timeseries.csv").read_bytes() == (cli_dir / "timeseries.csv").read_bytes()
    assert list(r.timeseries) == r.columns and r.columns[0] == "time_s"
    assert isinstance(r.timeseries["com_x_m"], np.ndarray) and len(r.timeseries["time_s"]) == 301


def test_simulate_options_are_checked_with_their_python_names():
    m, c = bioloco.Model(MODEL), bioloco.Controller.load(CONTROLLER)
    with pytest.raises(bioloco.InputError, match=r"^duration: 10000000 is outside \[0.001, 1000000\] s"):
        bioloco.simulate(m, c, duration=1e7)
    with pytest.raises(bioloco.InputError, match="integrator: unknown 'euler'"):
        bioloco.simulate(m, c, duration=1, integrator="euler")
    r = bioloco.simulate(m, c, duration=0.5, integrator="see2", accuracy=1e-3, record_every=0)
    assert r.timeseries == {} and r.summary["integrator"] == "see2"


def test_an_error_in_a_file_names_file_line_and_key_as_the_cli_does(tmp_path):
    bad = tmp_path / "bad_controller.yaml"
    text = (shutil.os.path.join("models", "controllers", "walk_1.25_default.yaml"))
    lines = open(text).read().splitlines()
    n = next(i for i, l in enumerate(lines) if re.match(r"\s+G_SOL:", l))
    lines[n] = re.sub(r"G_SOL:.*", "G_SOL: fast", lines[n])
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(bioloco.InputError) as e:
        bioloco.Controller.load(str(bad))
    message = str(e.value)
    assert re.match(rf"{re.escape(str(bad))}:{n + 1}:\d+: key 'stance.G_SOL'", message), message
    cli = run_cli("simulate", MODEL, "--controller", bad, "--out", tmp_path / "out", expect=2)
    assert message in cli.stderr


def test_the_gil_is_released_while_the_simulation_runs():
    import threading
    import time
    m, c = bioloco.Model(MODEL), bioloco.Controller.load(CONTROLLER)
    stamps, running = [], [True]

    def tick():
        while running[0]:
            stamps.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    try:
        t0 = time.monotonic()
        bioloco.simulate(m, c, duration=6, record_every=0)
        t1 = time.monotonic()
    finally:
        running[0] = False
        t.join()
    during = [s for s in stamps if t0 <= s <= t1]
    gaps = [b - a for a, b in zip(during, during[1:])] or [t1 - t0]
    # Held throughout, the GIL would stop the other thread for the whole run; released, it ticks on.
    assert len(during) > 10 and max(gaps) < 0.5 * (t1 - t0), (len(during), max(gaps), t1 - t0)

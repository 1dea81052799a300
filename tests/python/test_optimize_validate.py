"""optimize() with a stopping callback and resume; validate() against `bioloco validate`; Ctrl-C."""
import csv
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

import bioloco
from conftest import CONTROLLER, MODEL, ROOT, read_summary_yaml, run_cli


def tiny_scenario(tmp_path):
    """4 samples of 0.4 s per generation: a 2-generation run takes well under a second a generation."""
    path = tmp_path / "tiny.yaml"
    path.write_text(textwrap.dedent(f"""\
        format: bioloco-scenario/1
        name: tiny
        model: {ROOT / MODEL}
        controller: {ROOT / CONTROLLER}
        simulation: {{duration_s: 0.4}}
        objective: {{target_speed_mps: 1.25, failure_cost: 1.0e+6}}
        cmaes: {{population_size: 4, max_generations: 50, seed: 3}}
        free:
          - {{name: stance.G_SOL, step: 0.1}}
          - {{name: swing.d_SP, step: 0.5}}
        """))
    return str(path)


def test_optimize_stops_when_the_callback_says_so_and_resumes(tmp_path):
    scenario, out = tiny_scenario(tmp_path), tmp_path / "opt"
    seen = []

    def callback(generation, best, median, sigma):
        seen.append((generation, best, median, sigma))
        return generation < 2

    r = bioloco.optimize(scenario, out=str(out), threads=2, callback=callback)
    assert r["stop_reason"] == "callback" and r["generations"] == 2 and [s[0] for s in seen] == [1, 2]
    assert all(np.isfinite(s[1]) and s[2] >= s[1] and s[3] > 0 for s in seen)
    assert [h["generation_median"] for h in r["history"]] == [s[2] for s in seen]
    for f in ("checkpoint.txt", "best_controller.yaml", "generations.csv"):
        assert (out / f).exists(), f
    best = bioloco.Controller.load(r["best_controller"])
    assert best["stance.G_SOL"] == r["best_parameters"]["stance.G_SOL"]
    assert "bioloco optimize" in (out / "best_controller.yaml").read_text()
    with pytest.raises(bioloco.InputError, match="already holds a run"):
        bioloco.optimize(scenario, out=str(out), max_generations=3)
    r3 = bioloco.optimize(scenario, out=str(out), resume=True, max_generations=3)
    assert r3["generations"] == 3 and r3["stop_reason"] == "max_generations"
    assert [h["best_cost"] for h in r3["history"][:2]] == [h["best_cost"] for h in r["history"]]

    def failing(generation, best, median, sigma):
        raise ValueError("stop here")

    with pytest.raises(ValueError, match="stop here"):  # an exception in the callback stops the run, re-raised
        bioloco.optimize(scenario, out=str(tmp_path / "opt2"), callback=failing)
    assert (tmp_path / "opt2" / "checkpoint.txt").exists()


def test_validate_scores_equal_the_cli_table(tmp_path):
    result = tmp_path / "walk"
    r = bioloco.simulate(bioloco.Model(ROOT / MODEL), bioloco.Controller.load(CONTROLLER), duration=9, out=result)
    assert r.dir == str(result)
    run_cli("validate", result, "--reference", "auto", "--report", tmp_path / "report", "--no-plots")
    v = bioloco.validate([str(result)], reference="auto", report=str(tmp_path / "py_report"))
    with open(tmp_path / "report" / "table.csv") as f:
        table = list(csv.DictReader(f))
    assert len(table) == 1 and len(v.scores) == 1
    row, scores = table[0], v.scores[0]
    assert list(scores) == list(row)
    for key, value in scores.items():
        if isinstance(value, str):
            assert value == row[key], key
        else:
            assert value == float(row[key]), key  # table.csv holds exact numbers
    assert (tmp_path / "py_report" / "table.csv").read_text() == (tmp_path / "report" / "table.csv").read_text()
    curves = v.curves["walk"]
    assert len(curves["percent_gait_cycle"]) == 101 and "knee_flexion_deg_mean" in curves
    # In memory (no folder): the same scores to the CSV's 9 digits.
    mem = bioloco.validate(r).scores[0]
    assert mem["angle_average"] == pytest.approx(scores["angle_average"], rel=1e-5)
    # A batch goes on past a folder without a complete cycle, as the command does.
    short = tmp_path / "short"
    bioloco.simulate(bioloco.Model(MODEL), bioloco.Controller.load(CONTROLLER), duration=1, out=str(short))
    batch = bioloco.validate([str(result), str(short)])
    assert [s["result"] for s in batch.scores] == ["walk"] and batch.skipped[0][0] == str(short)
    with pytest.raises(bioloco.InputError, match="strikes: expected grf or phase, not 'heel'"):
        bioloco.validate(result, strikes="heel")
    with pytest.raises(bioloco.InputError, match="must be >= 0"):
        bioloco.validate(str(result), transient=-1)


def test_metabolic_rates_equal_the_cli(tmp_path):
    states = {
        "excitation": [0.5, 1.0], "activation": [0.4, 0.9], "normalized_fiber_length": [1.0, 0.8],
        "fiber_velocity_mps": [-0.1, 0.05], "active_fiber_force_N": [800.0, 2500.0],
        "passive_fiber_force_N": [0.0, 10.0], "mtu_force_N": [800.0, 2510.0], "force_length": [1.0, 0.9],
        "optimal_fiber_length_m": [0.04, 0.04], "max_contraction_velocity_lopt_per_s": [6.0, 6.0],
        "mass_kg": [0.5, 0.5], "slow_twitch_fraction": [0.8, 0.8]}
    path = tmp_path / "states.csv"
    with open(path, "w") as f:
        f.write(",".join(states) + "\n")
        for i in range(2):
            f.write(",".join(repr(v[i]) for v in states.values()) + "\n")
    run_cli("metabolics", "--input", path, "--out", tmp_path / "rates.csv", "--model", "umberger2010")
    with open(tmp_path / "rates.csv") as f:
        cli = list(csv.DictReader(f))
    py = bioloco.metabolic_rates(states, model="umberger2010")
    assert np.all(py["total_W"] > 0)
    for i, row in enumerate(cli):
        for k, v in row.items():
            assert py[k][i] == float(v), k
    assert bioloco.metabolic_rates(str(path), model="umberger2010")["total_W"].tolist() == py["total_W"].tolist()
    with pytest.raises(bioloco.InputError, match="missing columns"):
        bioloco.metabolic_rates({"activation": [0.5]})


def test_mtu_experiment_runs_the_battery_of_the_cli(tmp_path):
    py = bioloco.mtu_experiment("models/muscles/gh2010.yaml", muscles=["SOL"], out=str(tmp_path / "py"))
    run_cli("mtu-experiment", "models/muscles/gh2010.yaml", "--muscles", "SOL", "--out", tmp_path / "cli")
    assert set(py) >= {"activation_step", "twitch", "force_length", "force_velocity", "summary_yaml"}
    for name in ("activation_step", "twitch", "force_length", "force_velocity"):
        assert (tmp_path / "py" / f"{name}.csv").read_text() == (tmp_path / "cli" / f"{name}.csv").read_text(), name
    assert len(py["force_length"]["muscle"]) > 10


def test_ctrl_c_stops_a_long_simulation_with_a_partial_record(tmp_path):
    out = tmp_path / "long"
    code = (f"import bioloco\n"
            f"m, c = bioloco.Model('{MODEL}'), bioloco.Controller.load('{CONTROLLER}')\n"
            f"print('running', flush=True)\n"
            f"bioloco.simulate(m, c, duration=3000, stop_on_fall=False, out='{out}')\n")
    p = subprocess.Popen([sys.executable, "-c", code], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    assert p.stdout.readline().strip() == "running"
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    assert p.returncode != 0 and "KeyboardInterrupt" in err, err
    summary = read_summary_yaml(out / "summary.yaml")
    assert summary["status"] == "interrupted" and 0 < summary["simulated_time_s"] < 3000


def test_ctrl_c_stops_an_optimization_and_keeps_its_last_checkpoint(tmp_path):
    scenario, out = tiny_scenario(tmp_path), tmp_path / "opt"
    code = (f"import bioloco\n"
            f"def cb(g, best, median, sigma):\n"
            f"    print('generation', g, flush=True)\n"
            f"bioloco.optimize('{scenario}', out='{out}', threads=1, callback=cb)\n")
    p = subprocess.Popen([sys.executable, "-c", code], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    assert p.stdout.readline().split() == ["generation", "1"]  # one complete generation, then Ctrl-C
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    assert p.returncode != 0 and "KeyboardInterrupt" in err, err
    assert "interrupted" in err  # the optimizer's own log line (stderr)
    done = int(next(l for l in (out / "checkpoint.txt").read_text().splitlines() if l.startswith("generation ")).split()[1])
    assert 1 <= done < 50
    r = bioloco.optimize(scenario, out=str(out), resume=True, max_generations=done + 1)
    assert r["generations"] == done + 1 and r["stop_reason"] == "max_generations"

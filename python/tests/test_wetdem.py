"""The Python module against the CLI (ctest "python: ..."; pytest where installed, plain asserts otherwise).

Both sides run the same compiled library, so the comparisons are exact: the CLI writes 17 significant digits,
which round-trip a double, so every number read back from its CSV equals the module's bitwise (tolerance 0).
Environment: WETDEM_EXE (the wetdem binary), WETDEM_CLI_OUT (the folder of the CLI's runs: the fixture
"python: cli runs"), WETDEM_SOURCE (the source tree: examples/, reference/).
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

import wetdem

EXE = os.environ.get("WETDEM_EXE", "wetdem")
CLI_OUT = os.environ.get("WETDEM_CLI_OUT", "")
SOURCE = os.environ.get("WETDEM_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
CURVE_COLUMNS = ["suction_Pa", "saturation", "water_content", "volumetric_water_content", "suction_stress_Pa",
                 "mean_fusion_number", "bridges", "porosity", "relaxation_steps", "equilibrium"]


def example(name):
    return os.path.join(SOURCE, "examples", name)


def cli_json(*args):
    out = subprocess.run([EXE, *args, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def assert_same_curve(result, csv, what):
    for c in CURVE_COLUMNS:
        a, b = np.asarray(result[c], dtype=float), csv[c]
        assert a.shape == b.shape, f"{what}: {c}: {a.shape} rows against the CLI's {b.shape}"
        assert np.array_equal(a, b), f"{what}: {c}: max |diff| {np.max(np.abs(a - b))} (expected 0)"


_runs = {}


def run_example(name):
    """The module's run of examples/NAME.toml, once per test session."""
    if name not in _runs:
        _runs[name] = wetdem.run_scene(example(name + ".toml"))
    return _runs[name]


def test_swcc_of_a_random_scene_equals_the_cli():
    # the SWCC of examples/random-psd1.toml (300 spheres, radius expansion, fixed skeleton) run from Python
    # against `wetdem run` of the same file: same seed, same library, so bitwise the same curve
    result = run_example("random-psd1")
    cli = wetdem.read_csv(os.path.join(CLI_OUT, "random-psd1.csv"))
    assert result["particles"] == 300
    assert len(result["suction_Pa"]) == 31
    assert_same_curve(result, cli, "random-psd1")
    assert result["saturation"][0] > result["saturation"][-1]  # it drains


def test_result_h5_reads_back_as_the_csv():
    h5 = wetdem.read_result(os.path.join(CLI_OUT, "random-psd1.h5"))
    cli = wetdem.read_csv(os.path.join(CLI_OUT, "random-psd1.csv"))
    assert_same_curve(h5, cli, "random-psd1.h5")
    assert h5["scene_name"] == "random-psd1"
    assert h5["bridge_law"] == "toroidal" and h5["fusion_variant"] == "paper"
    assert "[packing]" in h5["scene_text"]
    assert h5["capillary_stress_Pa"].shape == (31, 3, 3)
    # suction stress = tr(sigma_cap) / 3 (docs/capillary.md), to round-off of the trace
    trace = np.trace(h5["capillary_stress_Pa"], axis1=1, axis2=2) / 3
    assert np.allclose(trace, h5["suction_stress_Pa"], rtol=1e-12, atol=1e-9)
    raw = wetdem.read_h5(os.path.join(CLI_OUT, "random-psd1.h5"))
    assert "/curve/saturation" in raw["datasets"] and "wetdem_version" in raw["attributes"]["/"]


def test_lattice_scene_from_a_dict_equals_the_file_and_the_closed_form():
    d = {"scene": {"name": "lattice-simple-cubic"},
         "packing": {"kind": "simple_cubic", "cells": 4, "diameter_mm": 0.2},
         "particles": {"fixed": True},
         "bridges": {"law": "toroidal", "surface_tension": 0.0728},
         "fusion": {"variant": "paper", "max_me": 8},
         "suction_test": {"path": "wetting", "suction_min_kPa": 0.1, "suction_max_kPa": 100, "points": 61}}
    from_dict = wetdem.run_scene(d)
    cli = wetdem.read_csv(os.path.join(CLI_OUT, "lattice-simple-cubic.csv"))
    assert_same_curve(from_dict, cli, "lattice from a dict")
    # verification: toroidal bridges on the fixed lattice equal eqs. (11)-(12) (docs/closed-forms.md: rel 1e-10)
    cf = wetdem.closed_form("simple_cubic", 0.2e-3, from_dict["suction_Pa"])
    assert np.allclose(from_dict["saturation"], cf["saturation"], rtol=1e-10, atol=1e-14)


def test_closed_form_equals_the_cli():
    for packing, alias in (("simple_cubic", "cubic"), ("fcc", "tetrahedral")):
        for su in (0.0, 500.0, 1000.0, 1e5):
            py = wetdem.closed_form(packing, 2e-4, su)
            cli = cli_json("closed-form", "--packing", alias, "--diameter", "2e-4", "--suction", repr(su))
            for k, c in (("saturation", "saturation"), ("suction_stress_Pa", "suction_stress"),
                         ("filling_angle", "filling_angle"), ("critical_suction_Pa", "critical_suction")):
                assert py[k] == cli[c], f"{packing} at {su} Pa: {k} {py[k]} != CLI {cli[c]}"
            assert py["fused"] == cli["fused"]


def test_every_bridge_law_vectorised_equals_scalar_and_the_cli():
    r1, su = 1e-4, 2000.0
    gaps = np.array([0.0, 1e-6, 5e-6])
    ratios = np.array([1.0, 2.0])
    for law in ("young-laplace", "toroidal", "willett", "rabinovich", "mikami"):
        r2 = r1 * ratios[:, None]  # broadcast: 2 x 3
        many = wetdem.bridge(law, r1, r2, gaps[None, :], su)
        assert many["force"].shape == (2, 3)
        for i, k in enumerate(ratios):
            for j, g in enumerate(gaps):
                one = wetdem.bridge(law, r1, r1 * k, g, su)
                assert isinstance(one["force"], float)
                for key in ("volume", "force", "filling_angle_1", "filling_angle_2", "rupture_gap"):
                    assert one[key] == many[key][i, j], f"{law}: {key} scalar vs array"
        cli = cli_json("bridge", "--law", law, "--r1", repr(r1), "--r2", repr(2 * r1), "--gap", "1e-06",
                       "--suction", repr(su))
        assert many["force"][1, 1] == cli["force"], f"{law}: force {many['force'][1, 1]} != CLI {cli['force']}"
        assert many["volume"][1, 1] == cli["volume"]


def test_fit_equals_the_cli_and_its_curve():
    data = os.path.join(SOURCE, "reference", "golden", "psd-study-small", "psd1-n500.csv")
    csv = wetdem.read_csv(data)
    py = wetdem.fit(csv["suction_Pa"], csv["saturation"], model="vg", curve_points=11)
    cli = cli_json("fit", "--model", "vg", data)
    assert py["converged"] and cli["converged"]
    for name in ("alpha", "n", "residual", "saturated"):
        assert py["parameters"][name] == cli["parameters"][name], name
    assert py["r_squared"] == cli["r_squared"]
    # the curve is the VG model at the fitted parameters (van Genuchten 1980, m = 1 - 1/n)
    p = py["parameters"]
    s = py["curve_suction_Pa"]
    m = 1 - 1 / p["n"]
    vg = p["residual"] + (p["saturated"] - p["residual"]) * (1 + (p["alpha"] * s) ** p["n"]) ** (-m)
    assert np.allclose(py["curve_water"], vg, rtol=1e-13, atol=0)
    assert math.isclose(s[0], csv["suction_Pa"].min(), rel_tol=1e-15)


def test_the_final_packing_of_the_result_h5_equals_the_run():
    # the packing stored in the CLI's result .h5 (/particles, /cell) against the module's run of the same
    # scene: the same doubles (tolerance 0); centres inside the cell, radii as prepared
    for name, count in (("random-psd1", 300), ("lattice-simple-cubic", 64)):
        run = run_example(name)
        h5 = wetdem.read_result(os.path.join(CLI_OUT, name + ".h5"))
        assert h5["position"].shape == (count, 3) and h5["radius"].shape == (count,)
        for key in ("position", "radius", "cell_lengths", "cell_origin"):
            assert np.array_equal(h5[key], run[key]), f"{name}: {key} differs from the module's run"
        assert h5["after_step"] == len(h5["suction_Pa"]) and h5["boundary"] == "periodic"
        assert np.all(h5["position"] >= 0) and np.all(h5["position"] < h5["cell_lengths"])


def test_a_packing_file_scene_equals_the_cli_and_the_lattice_it_holds():
    # examples/packing-file.toml reads examples/packing-file.xyzr (the 4^3 simple cubic lattice of
    # lattice-simple-cubic.toml, in mm): the module's run equals the CLI's bitwise; the stored centres are the
    # file's numbers times the unit (1 mm = 1e-3 m, the same product as the library's); the SWCC equals the
    # lattice scene's to 1e-12 relative (centres differ by the decimal rounding of the file, a few ulp)
    run = run_example("packing-file")
    cli = wetdem.read_csv(os.path.join(CLI_OUT, "packing-file.csv"))
    assert_same_curve(run, cli, "packing-file")
    h5 = wetdem.read_result(os.path.join(CLI_OUT, "packing-file.h5"))
    spheres = wetdem.read_packing(example("packing-file.xyzr"))
    assert np.array_equal(h5["position"], spheres["centre"] * 1e-3)
    assert np.array_equal(h5["radius"], spheres["radius"] * 1e-3)
    assert np.array_equal(h5["cell_lengths"], run["cell_lengths"]) and np.allclose(h5["cell_lengths"], 0.8e-3)
    lattice = wetdem.read_csv(os.path.join(CLI_OUT, "lattice-simple-cubic.csv"))
    for c in ("saturation", "suction_stress_Pa"):
        assert np.allclose(run[c], lattice[c], rtol=1e-12, atol=0), c


def test_packing_files_read_as_written():
    with tempfile.TemporaryDirectory() as d:
        xyzr = os.path.join(d, "spheres.txt")
        with open(xyzr, "w") as f:
            f.write("# x y z r\n0 0 0 0.5\n1.5 0.25 -2 0.125\n")
        p = wetdem.read_packing(xyzr)
        assert p["centre"].shape == (2, 3) and list(p["radius"]) == [0.5, 0.125] and p["box_lo"] is None
        lmp = os.path.join(d, "spheres.data")
        with open(lmp, "w") as f:
            f.write("t\n\n1 atoms\n0 2 xlo xhi\n0 2 ylo yhi\n0 2 zlo zhi\n\nAtoms # sphere\n\n1 1 0.5 2650 1 1 1\n")
        p = wetdem.read_packing(lmp)
        assert list(p["radius"]) == [0.25] and list(p["box_hi"]) == [2, 2, 2] and list(p["density"]) == [2650]


def test_bad_input_names_what_is_allowed():
    for call, words in ((lambda: wetdem.bridge("nonsense", 1e-4, 1e-4, 0, 1e3), "young-laplace"),
                        (lambda: wetdem.closed_form("hexagonal", 2e-4, 1e3), "simple_cubic"),
                        (lambda: wetdem.scene_from_dict({"packing": {"kind": "hexagonal"}}), "hexagonal"),
                        (lambda: wetdem.read_h5("/no/such/file.h5"), "/no/such/file.h5")):
        try:
            call()
        except ValueError as e:
            assert words in str(e), f"message '{e}' does not name '{words}'"
        else:
            raise AssertionError(f"no ValueError (expected one naming '{words}')")


if __name__ == "__main__":
    tests = [(n, f) for n, f in sorted(globals().items()) if n.startswith("test_") and callable(f)]
    for name, f in tests:
        f()
        print(f"ok   {name}")
    print(f"{len(tests)} tests passed (wetdem {wetdem.__version__}, commit {wetdem.build_commit})")

"""wetdem from Python: the closed forms, the bridge laws, scenes, runs, SWCC fits and the result files.

SI units throughout (m, Pa, N/m, rad, m^3, N), as in the library; scene files and dicts use the scene's keys,
whose unit is in the name (diameter_mm, suctions_kPa, contact_angle_deg). Bad input raises ValueError with
wetdem's message (it names the key or value and what is allowed). Reference: docs/python.md.
"""
import os

# OpenMP's wait policy, as for a plain `wetdem` command (issue #20 item 6, cli/openmp_wait_policy.hpp): PASSIVE
# unless the user set OMP_WAIT_POLICY (any value is kept). Set before anything can load the OpenMP runtime: GCC's
# libgomp reads it once, when it is loaded (here: with _wetdem below, or with numpy if its BLAS uses libgomp);
# LLVM's libomp at its first parallel region. A process that loaded libgomp before importing wetdem keeps the
# policy it had then (docs/python.md). The variable stays set for the process and its children.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import tempfile  # noqa: E402  (after the wait policy, as below)

import numpy as np  # noqa: E402

from . import _wetdem  # noqa: E402
from ._wetdem import BridgeLaw, CheckFailure, InputError, Scene, bridge_law_names  # noqa: E402

__version__ = _wetdem.__version__
build_commit = _wetdem.build_commit
compiler = _wetdem.compiler

__all__ = [
    "BridgeLaw", "Scene", "InputError", "CheckFailure", "bridge", "bridge_law_names", "closed_form",
    "load_scene", "scene_from_dict", "scene_toml", "run_scene", "fit", "read_h5", "read_result",
    "read_csv", "read_packing", "__version__",
]

WATER_SURFACE_TENSION = 0.0728  # N/m


def closed_form(packing, diameter, suction, surface_tension=WATER_SURFACE_TENSION, constants="geometry"):
    """Wang & Li (2015) eqs. (11)-(15) of a regular packing at each suction.

    packing: "simple_cubic" (alias "cubic") or "fcc" (alias "tetrahedral"); diameter in m; suction in Pa
    (scalar or array); constants "geometry" (from the lattice) or "paper" (as printed). Returns a dict of
    arrays shaped like `suction` (floats for a scalar suction): dimensionless_suction (r Su / gamma),
    filling_angle (rad), saturation, suction_stress_Pa, fused; plus critical_filling_angle (rad) and
    critical_suction_Pa.
    """
    scalar = np.ndim(suction) == 0
    out = _wetdem.closed_form(packing, float(diameter), np.asarray(suction, dtype=float),
                              float(surface_tension), constants)
    if scalar:
        out = {k: (v.item() if isinstance(v, np.ndarray) else v) for k, v in out.items()}
    return out


_laws = {}


def _law(name, table_file="", volume_law="toroidal"):
    key = (name, os.path.abspath(table_file) if table_file else "", volume_law)
    if key not in _laws:
        _laws[key] = BridgeLaw(name, table_file, volume_law)
    return _laws[key]


def bridge(law, r1, r2, gap, suction, contact_angle=0.0, surface_tension=WATER_SURFACE_TENSION,
           table_file="", volume_law="toroidal"):
    """A liquid bridge between two spheres under suction control, by the law named `law`.

    law: one of bridge_law_names() (young-laplace, table, toroidal, willett, rabinovich, mikami); radii r1,
    r2 and the surface gap in m, suction in Pa, contact_angle in rad, surface_tension in N/m. Scalars give
    floats; arrays (any mix, broadcast by numpy) give arrays of the broadcast shape: exists, volume (m^3),
    force (N, attractive positive), filling_angle_1, filling_angle_2 (rad), neck_radius, rupture_gap (m).
    table_file: the HDF5 table of `wetdem bridge-table` (law "table"); volume_law: the volume of the
    regression laws (toroidal or young-laplace).
    """
    args = np.broadcast_arrays(*[np.asarray(a, dtype=float) for a in
                                 (r1, r2, gap, suction, contact_angle, surface_tension)])
    shape = args[0].shape
    flat = [np.ascontiguousarray(a).reshape(-1) for a in args]
    out = _law(law, table_file, volume_law)._evaluate(*flat)
    if shape == ():
        return {k: v[0].item() for k, v in out.items()}
    return {k: v.reshape(shape) for k, v in out.items()}


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise ValueError(f"scene value {v!r}: allowed: bool, int, float, str and lists of them")


def scene_toml(scene):
    """The TOML text of a scene given as a dict of sections, e.g. {"packing": {"kind": "fcc", ...}};
    a nested dict is a subsection ({"packing": {"psd": {...}}} -> [packing.psd])."""
    lines = []

    def section(name, table):
        plain = {k: v for k, v in table.items() if not isinstance(v, dict)}
        lines.append(f"[{name}]")
        lines.extend(f"{k} = {_toml_value(v)}" for k, v in plain.items())
        lines.append("")
        for k, v in table.items():
            if isinstance(v, dict):
                section(f"{name}.{k}", v)

    for name, table in scene.items():
        if not isinstance(table, dict):
            raise ValueError(f"scene key {name!r}: every top-level key is a section (a dict)")
        section(name, table)
    return "\n".join(lines)


def scene_from_dict(scene, name="<dict>"):
    """A Scene from a dict of sections (the keys of a scene file); validated as a file would be."""
    return _wetdem.parse_scene(scene_toml(scene), name)


def load_scene(scene):
    """A Scene from a file path, a dict of sections, or a Scene (returned as is)."""
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, dict):
        return scene_from_dict(scene)
    return _wetdem.load_scene(os.fspath(scene))


def run_scene(scene, out=None, vtk=False, quiet=True):
    """Runs a scene (path, dict or Scene) as `wetdem run` does and returns its records as numpy arrays:
    suction_Pa, saturation, water_content, volumetric_water_content, suction_stress_Pa, mean_fusion_number,
    bridges, porosity, coordination, flooded_fraction, overfilled, relaxation_steps, equilibrium,
    mean_stress_Pa, capillary_stress_Pa (n x 3 x 3); and scene_name, particles, initial_porosity, written
    (the files), packing_seconds, suction_test_seconds. out: folder for the .csv/.h5 (a temporary folder,
    removed afterwards, when None)."""
    s = load_scene(scene)
    if out is None:
        with tempfile.TemporaryDirectory(prefix="wetdem-") as tmp:
            result = _wetdem.run_scene(s, tmp, vtk, quiet)
            result["written"] = []
            return result
    os.makedirs(out, exist_ok=True)
    return _wetdem.run_scene(s, os.fspath(out), vtk, quiet)


def fit(suction_Pa, water, model="vg", fix_residual=None, fix_saturated=None, curve_points=201):
    """Fits a retention model (vg: van Genuchten, m = 1 - 1/n; bc: Brooks-Corey; fx: Fredlund-Xing) to an
    SWCC, as `wetdem fit` does. Returns model, converged, message, parameters (vg: alpha 1/Pa, n, residual,
    saturated; bc: air_entry Pa, lambda, ...; fx: a Pa, n, m, ...), standard_errors, r_squared, rmse,
    air_entry_inverse_alpha_Pa, air_entry_tangent_Pa and, if converged, the fitted curve at curve_points
    log-spaced suctions over the data's positive range: curve_suction_Pa, curve_water."""
    s = np.ascontiguousarray(suction_Pa, dtype=float)
    w = np.ascontiguousarray(water, dtype=float)
    out = _wetdem.fit(model, s, w, fix_residual, fix_saturated)
    if out["converged"]:
        positive = s[s > 0]
        grid = np.geomspace(positive.min(), positive.max(), int(curve_points))
        out["curve_suction_Pa"] = grid
        out["curve_water"] = _wetdem.fit_water(model, out["parameters"], grid)
    return out


def read_h5(path):
    """Every dataset and attribute of an HDF5 file wetdem wrote (a run's .h5, a snapshot, a bridge table,
    VTKHDF): {"datasets": {"/curve/saturation": array, ...}, "attributes": {"/": {"scene_name": ...}, ...}}.
    The layout of each file: docs/h5-layout.md."""
    return _wetdem.read_h5(os.fspath(path))


def read_result(path):
    """The curve of a `wetdem run` result (.h5): {column: array} for every /curve dataset (suction_Pa,
    saturation, ..., capillary_stress_Pa n x 3 x 3) plus the root attributes (scene_name, scene_text,
    bridge_law, fusion_variant, path, skeleton, max_me, wetdem_version) and, in files that store it, the
    packing after the last step: position (N x 3, m, folded into the cell), radius (N, m), cell_lengths and
    cell_origin (3, m), boundary, after_step (the steps done when it was written)."""
    h5 = read_h5(path)
    data = h5["datasets"]
    curve = {k[len("/curve/"):]: v for k, v in data.items() if k.startswith("/curve/")}
    if not curve:
        raise ValueError(f"{path}: no /curve group: not a result of `wetdem run` with a [suction_test]")
    curve.update(h5["attributes"].get("/", {}))
    if "/particles/position" in data:
        curve["position"] = data["/particles/position"]
        curve["radius"] = data["/particles/radius"]
        curve["cell_lengths"] = data["/cell/lengths"]
        curve["cell_origin"] = data["/cell/origin"]
        curve["boundary"] = h5["attributes"]["/cell"]["boundary"]
        curve["after_step"] = int(np.asarray(h5["attributes"]["/particles"]["after_step"]).reshape(-1)[0])
    return curve


def read_packing(path, format=None):
    """A packing made elsewhere: x y z r text (Yade's ymport.text layout; format "xyzr" or "yade") or a LAMMPS
    data file of atom_style sphere ("lammps"; by default from the extension .data/.lmp/.lammps). Returns
    centre (N x 3), radius (N), density (LAMMPS: per atom), box_lo, box_hi (LAMMPS: the header's box), the
    numbers as written in the file (no unit applied)."""
    return _wetdem.read_packing(os.fspath(path), format or "")


def read_csv(path):
    """A CSV table wetdem writes or reads (header line, '#' comments): {column: float array}."""
    with open(path) as f:
        rows = [line.strip() for line in f if line.strip() and not line.lstrip().startswith("#")]
    header = [c.strip() for c in rows[0].split(",")]
    data = np.array([[float(x) for x in r.split(",")] for r in rows[1:]], dtype=float).reshape(-1, len(header))
    return {name: data[:, i] for i, name in enumerate(header)}

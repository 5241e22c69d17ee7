#!/usr/bin/env python3
"""Runs examples/random-psd1.toml from Python, fits van Genuchten to its SWCC and plots both (matplotlib).

    python3 examples/swcc.py [OUT_DIR]        # OUT_DIR/random-psd1.{csv,h5}, OUT_DIR/swcc.png

Needs the wetdem module (`cmake --install build/release --prefix ~/.local`, or PYTHONPATH=build/release/python)
and numpy; the figure needs matplotlib (Debian: python3-matplotlib), without it the script says so and stops
after the fit. Units: suction in Pa inside, kPa on the plot.
"""
import os
import sys

import numpy as np

import wetdem

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else "my-run"

result = wetdem.run_scene(os.path.join(here, "random-psd1.toml"), out=out)
fit = wetdem.fit(result["suction_Pa"], result["saturation"], model="vg")
if not fit["converged"]:
    sys.exit(f"the van Genuchten fit did not converge: {fit['message']}")
p = fit["parameters"]
print(f"{result['particles']} spheres, porosity {result['porosity'][0]:.4f}, {len(result['suction_Pa'])} suctions")
print(f"van Genuchten: alpha {p['alpha']:.6g} 1/Pa ({p['alpha'] * 98.0665:.4g} 1/cm), n {p['n']:.4g}, "
      f"S_r {p['residual']:.4g}, S_s {p['saturated']:.4g}, R^2 {fit['r_squared']:.4f}")

try:
    import matplotlib
    matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib not installed (apt-get install python3-matplotlib): no figure")
    sys.exit(0)

fig, ax = plt.subplots(figsize=(7, 4.5))
ax.semilogx(result["suction_Pa"] / 1e3, result["saturation"], "o", ms=4, label="DEM, 300 spheres")
ax.semilogx(fit["curve_suction_Pa"] / 1e3, fit["curve_water"], "-", label=f"VG fit, n = {p['n']:.3g}")
ax.set_xlabel("matric suction (kPa)")
ax.set_ylabel("degree of saturation $S_r$")
ax.set_ylim(0, 1.05)
ax.grid(True, which="both", alpha=0.3)
ax.legend(loc="best")
figure = os.path.join(out, "swcc.png")
fig.savefig(figure, dpi=120, bbox_inches="tight")
print(f"figure {figure}")

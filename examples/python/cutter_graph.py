"""A small sweep of the default bit from Python, and its cutter graph: the mean normal force of
every cutter against its radius, one line per rate of penetration.

    /usr/bin/python3 examples/python/cutter_graph.py [cutter_graph.png]

The sweep's folder (results/python-sweep) keeps its sets, so a rerun only plots. The tables are
dicts of NumPy columns: pandas.DataFrame(sweep.table) makes a data frame of one."""
import sys

import matplotlib

matplotlib.use("Agg")  # a file, no window
import matplotlib.pyplot as plt

import bitsim

bit = bitsim.bit()
print(f"{bit['name']}: {len(bit['cutters']['id'])} cutters on {bit['blades']} blades")

# Two rates of penetration, coarse voxels and 2 degree steps: enough to compare, quick to run.
sweep = bitsim.sweep(grid={"motion.rop": [10, 30]}, out="results/python-sweep",
                     overrides=["voxel.size=0.5", "run.step_deg=2"])
print(f"{'set':>3} {'ROP m/h':>8} {'WOB kN':>8} {'TOB kN.m':>9} {'MSE MPa':>8}")
for i, number in enumerate(sweep.table["set"]):
    print(f"{number:3d} {sweep.table['motion.rop'][i]:8g} {sweep.table['wob_N_mean'][i] / 1e3:8.2f} "
          f"{sweep.table['tob_Nm_mean'][i] / 1e3:9.3f} {sweep.table['mse_MPa_mean'][i]:8.1f}")

figure, axes = plt.subplots(figsize=(7, 4))
for i, number in enumerate(sweep.table["set"]):
    result = sweep.result(int(number))
    cutters = sorted(result.summary["cutters"], key=lambda cutter: cutter["radius_mm"])
    axes.plot([c["radius_mm"] for c in cutters], [c["fn_N"]["mean"] for c in cutters], marker="o", markersize=3,
              label=f"ROP {sweep.table['motion.rop'][i]:g} m/h")
rpm = result.summary["config"]["motion"]["rpm"]
axes.set_xlabel("cutter radius (mm)")
axes.set_ylabel("mean normal force (N)")
axes.set_title(f"Cutter graph: {bit['name']}, {rpm:g} rpm")
axes.legend()
axes.grid(alpha=0.3)
figure.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "cutter_graph.png"
figure.savefig(out, dpi=120)
print(f"wrote {out}")

"""Side to side at several frequencies, switching against fixed middle gains, from Python: the
worst joint's max |error| per frequency, plotted with matplotlib (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/sweep_frequency.py [OUT.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt

import hydroleg

root = os.path.dirname(hydroleg.DEFAULT_MODEL) + "/.."
scenarios = [os.path.join(root, "scenarios", f"side_to_side_{kind}.yaml") for kind in ("switching", "fixed")]
frequencies = [0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6]

cells = hydroleg.sweep(scenarios, set={"motion.frequency_hz": frequencies})

fig, ax = plt.subplots(figsize=(6.4, 4.0))
for path, style in zip(scenarios, ("o-", "s--")):
    name = os.path.splitext(os.path.basename(path))[0]
    mine = [c for c in cells if c["scenario"] == name]
    f = [c["set"]["motion.frequency_hz"] for c in mine]
    err = [1000 * c["worst_max_abs_error_rad"] for c in mine]
    ax.plot(f, err, style, label=name.replace("side_to_side_", ""))
    for c in mine:
        if c["fell"]:
            ax.annotate(f"fell {c['fall_time_s']:.1f} s", (c["set"]["motion.frequency_hz"], 1000 * c["worst_max_abs_error_rad"]),
                        textcoords="offset points", xytext=(-52, -4), fontsize=8)
    print(name, " ".join(f"{fi:.2f}:{e:.1f}{'F' if c['fell'] else ''}" for fi, e, c in zip(f, err, mine)))
ax.set_xlabel("side-to-side frequency [Hz]")
ax.set_ylabel("worst joint's max |error| [mrad]")
ax.set_title("side to side, 0.12 m p-p: switching against fixed middle gains")
ax.grid(alpha=0.3)
ax.legend()
out = sys.argv[1] if len(sys.argv) > 1 else "sweep_frequency.png"
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)

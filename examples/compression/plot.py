"""Plots the compression test: stress-strain curve with crack counts, and the crack map.
Writes stress_strain.png, cracks.png and results.txt (peak strength, modulus, crack counts)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

d = np.loadtxt("stress_strain.dat")
strain, stress, intact, tensile, shear = d.T
peak = stress.argmax()
# modulus: least-squares slope between 10 % and 50 % of the peak stress, before the peak
pre = slice(0, peak + 1)
sel = (stress[pre] >= 0.1 * stress[peak]) & (stress[pre] <= 0.5 * stress[peak])
modulus = np.polyfit(strain[pre][sel], stress[pre][sel], 1)[0]

fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(strain * 100, stress / 1e6, "k-", label="axial stress")
ax.plot(strain[peak] * 100, stress[peak] / 1e6, "ro", label=f"peak {stress[peak]/1e6:.1f} MPa")
ax.set_xlabel("axial strain (%)")
ax.set_ylabel("axial stress (MPa)")
ax2 = ax.twinx()
ax2.plot(strain * 100, tensile, "b--", label="tensile cracks")
ax2.plot(strain * 100, shear, "g--", label="shear cracks")
ax2.set_ylabel("broken bonds")
lines = ax.get_legend_handles_labels()
lines2 = ax2.get_legend_handles_labels()
ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper left", fontsize=8)
ax.set_title(f"Uniaxial compression, paper's rock bonds: E = {modulus/1e9:.1f} GPa")
fig.tight_layout()
fig.savefig("stress_strain.png", dpi=120, metadata={"Software": None})

# crack map from the last dump local snapshot: break_x break_y status break_step
rows = []
with open("cracks.dump") as f:
    lines = f.read().splitlines()
starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: ENTRIES")]
if starts:
    for l in lines[starts[-1] + 1:]:
        if l.startswith("ITEM"):
            break
        rows.append([float(v) for v in l.split()])
rows = np.array(rows).reshape(-1, 4)
fig, ax = plt.subplots(figsize=(3.5, 6))
for status, colour, name in ((1, "b", "tensile"), (2, "g", "shear")):
    m = rows[:, 2] == status
    ax.plot(rows[m, 0], rows[m, 1], ".", color=colour, ms=3, label=f"{name} ({m.sum()})")
ax.set_aspect("equal")
ax.set_xlim(0, 0.5)
ax.set_ylim(0, 1)
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.legend(fontsize=8, loc="upper right")
ax.set_title("broken bonds at the end")
fig.tight_layout()
fig.savefig("cracks.png", dpi=120, metadata={"Software": None})

with open("results.txt", "w") as f:
    f.write(f"peak_stress_MPa {stress[peak]/1e6:.2f}\n")
    f.write(f"strain_at_peak_percent {strain[peak]*100:.4f}\n")
    f.write(f"modulus_GPa {modulus/1e9:.2f}\n")
    f.write(f"bonds_initial {int(intact[0] + tensile[0] + shear[0])}\n")
    f.write(f"tensile_cracks_final {int(tensile[-1])}\nshear_cracks_final {int(shear[-1])}\n")
    f.write(f"tensile_cracks_at_peak {int(tensile[peak])}\nshear_cracks_at_peak {int(shear[peak])}\n")
print(open("results.txt").read())

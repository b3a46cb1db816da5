"""The paper's experiments (R², S²): tables and path plots."""
import matplotlib.pyplot as plt
import numpy as np

from .common import fraction_of, save


PAPER_TITLES = {"paper_r2": "R² (§3)", "paper_s2": "S² (§4)"}


PAPER_CLAIMS = {"paper_r2": "paths that \"approached a straight line\" (Fig. 6, no lengths given)",
                "paper_s2": "a path that \"practically becomes a great circle\" (Fig. 7, no lengths given)"}


def paper(out, results, figures, settings, paths):
    shuttling = [p for p in figures if settings.get(p, {}).get("shuttle")]
    out.append("## The paper's experiments\n")
    out.append(f"Local pursuit from the paper's initial paths with its separations, step ε = "
               f"{fraction_of(settings['step_fraction'], 'Δ')} (a near-continuous pursuit). "
               f"Shuttling (even trips drive back): {', '.join(shuttling) or 'none'}; the others are successive "
               "vehicles, no shuttling. Lengths L_k after trip k, ratio to the optimum.\n")
    for name, f in figures.items():
        title = f"{PAPER_TITLES.get(name, name)}, Δ = {f['separation']:g}, optimum {f['optimum']:.6f}"
        out.append(f"### {title}\n")
        out.append("| trip | L_k | L_k / optimum | states |")
        out.append("|---:|---:|---:|---:|")
        for trip, length, ratio, states in f["first"]:
            out.append(f"| {trip} | {length:.6f} | {ratio:.6f} | {states} |")
        trip, length, ratio = f["last"]
        out.append("")
        out.append(f"After {trip} trips: L = {length:.6f} (ratio {ratio:.6f}). Trips to within 1% of the optimum: "
                   f"{f['within_1pct']}; within 0.1%: {f['within_01pct']}.\n")
        if f["excess_after_7"] is not None and name in PAPER_CLAIMS:
            out.append(f"Against the paper: it reports {PAPER_CLAIMS[name]} after 7 trips; here trip 7 is still "
                       f"{100 * f['excess_after_7']:.1f}% above the optimum, and reaching 1% takes "
                       f"{f['within_1pct']} trips. The shape agrees (monotone, smooth straightening); the paper's "
                       "\"seven\" is not reproduced quantitatively at its separation.\n")
        out.append(f"![{name}]({name}.png)\n")
        plot_paper(results, name, title, f, paths.get(name, {}))


def orthographic(points, centre):
    """Orthographic projection of unit vectors onto the plane facing `centre`."""
    c = centre / np.linalg.norm(centre)
    east = np.cross([0.0, 0.0, 1.0], c)
    east /= np.linalg.norm(east)
    north = np.cross(c, east)
    p = np.asarray(points)
    return p @ east, p @ north, p @ c


def great_circle_polyline(points, pieces=24):
    """The polyline through `points` with each segment drawn as its great-circle arc."""
    p = np.asarray(points)
    dense = [p[0]]
    for a, b in zip(p[:-1], p[1:]):
        angle = np.arctan2(np.linalg.norm(np.cross(a, b)), a @ b)
        if angle < 1e-9:
            dense.append(b)
            continue
        for t in np.linspace(0.0, 1.0, pieces + 1)[1:]:
            dense.append((np.sin((1 - t) * angle) * a + np.sin(t * angle) * b) / np.sin(angle))
    return np.asarray(dense)


def plot_paper(results, name, title, figures, paths):
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8))
    trips = sorted(paths)
    shades = plt.cm.Blues(np.linspace(0.35, 1.0, len(trips)))
    if trips and name == "paper_s2":
        start, goal = np.array(paths[0][0]), np.array(paths[0][-1])
        centre = great_circle_polyline(paths[0]).mean(axis=0)  # faces the initial path
        u, v, w = orthographic(great_circle_polyline([start, goal]), centre)
        ax.plot(np.where(w >= 0, u, np.nan), np.where(w >= 0, v, np.nan), "k--", lw=0.8, label="great circle")
        t = np.linspace(0, 2 * np.pi, 200)
        ax.plot(np.cos(t), np.sin(t), color="0.6", lw=0.8)
        for trip, colour in zip(trips, shades):
            u, v, w = orthographic(great_circle_polyline(paths[trip]), centre)
            u, v = np.where(w >= 0, u, np.nan), np.where(w >= 0, v, np.nan)  # the visible hemisphere only
            ax.plot(u, v, color="tab:orange" if trip == 0 else colour, label=f"trip {trip}",
                    lw=1.5 if trip == 0 else 1.2)
        for point, label in ((start, "start"), (goal, "goal")):
            u, v, _ = orthographic([point], centre)
            ax.annotate(label, (u[0], v[0]), textcoords="offset points", xytext=(4, 4), fontsize=8)
            ax.plot(u, v, "k.", ms=6)
        ax.set_title("paths on S² (orthographic view of the front hemisphere)")
    else:
        for trip, colour in zip(trips, shades):
            xy = np.asarray(paths[trip])
            style = dict(marker="o", ms=3, lw=1.5) if trip == 0 else dict(lw=1.2)
            ax.plot(xy[:, 0], xy[:, 1], color="tab:orange" if trip == 0 else colour, label=f"trip {trip}",
                    **style)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title("paths in the plane")
    ax.set_aspect("equal")
    ax.legend(fontsize=7)
    k, excess = zip(*figures["excess"])
    bx.semilogy(k, excess, "o-", ms=3)
    bx.axhline(1e-3, color="0.5", ls="--", lw=0.8)
    bx.set_xlabel("trip k")
    bx.set_ylabel("L_k / optimum − 1")
    bx.set_title("excess length per trip")
    fig.suptitle(title)
    save(fig, results, f"{name}.png")


# Optimiser comparisons.

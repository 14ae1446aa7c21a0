#!/usr/bin/env python3
"""Tables, plot data and plot script of docs/accuracy-cost-impact.md (issue 18), from the runs
of docs/accuracy-cost-impact.sh in docs/data/accuracy-cost-impact/.

Replaces the part of docs/accuracy-cost-impact.md between the markers <!-- tables --> and
<!-- /tables --> (the prose around them is written by hand), and writes plate.dat, debris.dat
and plot.gp next to the runs (gnuplot docs/data/accuracy-cost-impact/plot.gp draws
docs/accuracy-cost-impact.png). For each error level (5 % and 2 %) it names the cheapest run
that reaches it: wall time as measured, one run each."""
import glob
import json
import math
import os

here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "data", "accuracy-cost-impact")
levels = (0.05, 0.02)  # the debris clouds' levels (issue 18)
plate_levels = (0.02, 0.01, 0.005, 0.002)


failures = []  # the records of runs that failed or ran out of time


def load(pattern):
    runs = []
    for path in sorted(glob.glob(os.path.join(data, pattern))):
        with open(path) as f:
            run = json.load(f)
        if "failed" in run:
            failures.append(run)
        else:
            runs.append(run)
    return runs


def plate_rows():
    rows = []
    for r in load("plate-*.json"):
        e = r["relative_error"]
        rows.append({
            "scheme": r["interaction"], "n": r["particles"], "wall": r["wall_time_s"],
            "steps": r["steps"], "p": e["plateau_pressure"], "us": e["shock_speed"],
            "ufs": e["free_surface_velocity"]})
    rows.sort(key=lambda x: (x["scheme"], x["n"]))
    return rows


def debris_rows():
    """One row per (scheme, geometry, spacing): both shots, the largest of their six errors."""
    shots = {}
    for r in load("debris-*.json"):
        key = (r["interaction"], r["geometry"], r["spacing_mm"])
        shots.setdefault(key, []).append(r)
    rows = []
    for (scheme, geometry, spacing), runs in shots.items():
        if len(runs) != 2:
            continue  # a shot missing: no row rather than half of one
        errors = {}
        for r in runs:
            for name, value in r["experiment"]["relative_error"].items():
                errors[r["case"] + " " + name] = value
        worst = max(errors, key=lambda k: abs(errors[k]))
        rows.append({
            "scheme": scheme, "geometry": geometry, "spacing": spacing,
            "wall": sum(r["wall_time_s"] for r in runs),
            "particles": "/".join(str(r["particles"]) for r in sorted(runs, key=lambda r: r["case"])),
            "worst": abs(errors[worst]), "worst_at": worst, "errors": errors})
    rows.sort(key=lambda x: (x["scheme"], x["geometry"], -x["spacing"]))
    return rows


def percent(x, digits=1):
    return "%+.*f %%" % (digits, 100 * x)


def cheapest(rows, error_of, label_of, levels=levels):
    lines = []
    for level in levels:
        reached = [r for r in rows if abs(error_of(r)) <= level]
        if not reached:
            lines.append("- within %g %%: no run" % (100 * level))
            continue
        best = min(reached, key=lambda r: r["wall"])
        lines.append("- within %g %%: %s, %.2f s" % (100 * level, label_of(best), best["wall"]))
    return lines


def main():
    plate = plate_rows()
    debris = debris_rows()
    out = []
    out.append("### Plate 6061-T6 on 6061-T6 at 6.7 km/s\n")
    out.append("| scheme | particles | wall s | steps | plateau p | U_s | u_fs |")
    out.append("|---|---:|---:|---:|---:|---:|---:|")
    for r in plate:
        out.append("| %s | %d | %.3f | %d | %s | %s | %s |" % (
            r["scheme"], r["n"], r["wall"], r["steps"], percent(r["p"], 3), percent(r["us"], 3),
            percent(r["ufs"], 2)))
    label = lambda r: "%s at %d particles" % (r["scheme"], r["n"])
    out.append("\nThe cheapest run with the plateau pressure within each level:\n")
    out += cheapest(plate, lambda r: r["p"], label, plate_levels)
    out.append("\nThe cheapest run with all three (p, U_s, u_fs) within each level:\n")
    out += cheapest(plate, lambda r: max(abs(r["p"]), abs(r["us"]), abs(r["ufs"])), label,
                    plate_levels)
    out.append("\n### Piekutowski's 4-1289 and 4-1291: the largest of the six errors\n")
    out.append("Wall time: both shots together. Errors: u_c1, u_c2, u_c4 of each shot against "
               "the experiment (docs/validation.md's definitions).\n")
    out.append("| scheme | geometry | spacing mm | particles | wall s | largest error | where |")
    out.append("|---|---|---:|---|---:|---:|---|")
    for r in debris:
        out.append("| %s | %s | %g | %s | %.1f | %s | %s |" % (
            r["scheme"], r["geometry"], r["spacing"], r["particles"], r["wall"],
            percent(r["errors"][r["worst_at"]]), r["worst_at"]))
    out.append("\nThe cheapest run with all six within each level:\n")
    out += cheapest(debris, lambda r: r["worst"],
                    lambda r: "%s, %s at %g mm" % (r["scheme"], r["geometry"], r["spacing"]))
    if failures:
        out.append("\nRuns that did not finish (no row above; exit status 124: stopped at the "
                   "time limit):\n")
        for f in failures:
            out.append("- `%s`: exit status %d (limit %d s)" % (
                f["failed"], f["exit_status"], f["limit_s"]))
    doc_path = os.path.join(here, "accuracy-cost-impact.md")
    with open(doc_path) as f:
        doc = f.read()
    begin, end = "<!-- tables -->\n", "<!-- /tables -->"
    if begin not in doc or end not in doc:
        raise SystemExit(doc_path + ": the markers " + begin.strip() + " and " + end + " are missing")
    head, rest = doc.split(begin, 1)
    tail = rest.split(end, 1)[1]
    with open(doc_path, "w") as f:
        f.write(head + begin + "\n".join(out) + "\n" + end + tail)

    with open(os.path.join(data, "plate.dat"), "w") as f:
        f.write("# scheme particles wall_s |plateau p error|\n")
        for scheme in sorted({r["scheme"] for r in plate}):
            f.write("# %s\n" % scheme)
            for r in plate:
                if r["scheme"] == scheme:
                    # a floor for the log scale: a plateau exact to 1e-5 plots at 1e-5
                    f.write("%s %d %.6g %.6g\n" % (scheme, r["n"], r["wall"],
                                                   max(abs(r["p"]), 1e-5)))
            f.write("\n\n")
    with open(os.path.join(data, "debris.dat"), "w") as f:
        f.write("# scheme geometry spacing_mm wall_s largest|error|\n")
        for key in sorted({(r["scheme"], r["geometry"]) for r in debris}):
            f.write("# %s %s\n" % key)
            for r in debris:
                if (r["scheme"], r["geometry"]) == key:
                    f.write("%s-%s %s %g %.6g %.6g\n" % (
                        key[0], key[1], key[1], r["spacing"], r["wall"], r["worst"]))
            f.write("\n\n")
    write_plot_script(sorted({r["scheme"] for r in plate}),
                      sorted({(r["scheme"], r["geometry"]) for r in debris}))
    print("\n".join(out))


def write_plot_script(plate_schemes, debris_keys):
    """plot.gp: the plate's pressure error and the debris clouds' largest error against wall
    time, one line per scheme (debris: RZ solid, 3D dashed; the same colour per scheme)."""
    schemes = sorted(set(plate_schemes) | {s for s, _ in debris_keys})
    palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
               "#7f7f7f", "#bcbd22", "#17becf", "#000000", "#aec7e8"]
    colour = {s: palette[k % len(palette)] for k, s in enumerate(schemes)}
    gp = ["# Written by docs/accuracy-cost-impact.py; from the repository root:",
          "#   gnuplot docs/data/accuracy-cost-impact/plot.gp",
          'set terminal pngcairo size 1400,520 font ",10"',
          'set output "docs/accuracy-cost-impact.png"',
          "set multiplot layout 1,2", "set logscale xy", 'set format y "10^{%L}"', "set grid",
          "set key outside right",
          'set xlabel "wall time per run (s, two threads)"',
          'set title "plate 6061-T6 on 6061-T6 at 6.7 km/s, 100 ... 800 particles"',
          'set ylabel "|plateau pressure error|"']
    parts = []
    for k, s in enumerate(plate_schemes):
        parts.append('"docs/data/accuracy-cost-impact/plate.dat" index %d using 3:4 with '
                     'linespoints lw 2 pt 7 lc rgb "%s" title "%s"' % (k, colour[s], s))
    gp.append("plot " + ", \\\n     ".join(parts))
    gp += ['set title "4-1289 and 4-1291: RZ 0.4 / 0.2 / 0.1 mm (solid), 3D 0.8 / 0.4 mm (dashed)"',
           'set ylabel "largest |error| of the six velocities"',
           "set arrow 1 from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 3",
           "set arrow 2 from graph 0, first 0.02 to graph 1, first 0.02 nohead dt 3"]
    parts = []
    for k, (s, g) in enumerate(debris_keys):
        parts.append('"docs/data/accuracy-cost-impact/debris.dat" index %d using 4:5 with '
                     'linespoints lw 2 pt 7 lc rgb "%s" dt %d title "%s %s"'
                     % (k, colour[s], 1 if g == "rz" else 2, s, g))
    gp.append("plot " + ", \\\n     ".join(parts))
    gp.append("unset multiplot")
    with open(os.path.join(data, "plot.gp"), "w") as f:
        f.write("\n".join(gp) + "\n")


if __name__ == "__main__":
    main()

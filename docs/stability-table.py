#!/usr/bin/env python3
"""Updates the numeric columns (N, L1 ρ, budgets, steps, wall s) of the 1D stress table in
docs/stability.md from the MESSAGE lines of test_stability_1d, for the interactions named; the
hand-written notes column is kept. Usage:
  ctest --test-dir <build> -R test_stability_1d -V | grep 'MESSAGE: |' > rows.txt
  python3 docs/stability-table.py rows.txt docs/stability.md riemann2 riemann2-kc
The MESSAGE lines of the other stability files (`ctest -L stability -V`) are passed over.
"""
import sys


def short_exponent(x):
    """0.42 as 0.42; 4.9e-06 as 4.9e-6 (the table's style)."""
    if abs(x) >= 0.01:
        return "%.2g" % x
    mantissa, exponent = ("%.1e" % x).split("e")
    return "%se%d" % (mantissa, int(exponent))


def rows_of(messages):
    """{(case, interaction, integrator): the six numeric cells} from the MESSAGE lines."""
    rows = {}
    for line in open(messages):
        cells = [c.strip() for c in line.split("MESSAGE:", 1)[1].strip().strip("|").split("|")]
        if len(cells) < 9 or cells[2] not in ("ssp_rk2", "leapfrog"):
            continue  # a row of another stability file (Mie-Grüneisen, Noh/Sedov)
        case, interaction, integrator, n, l1, energy, momentum, steps, wall = cells[:9]
        if l1 == "FAILED":
            values = [n, "**fails**", "", "", steps, "%.2f" % float(wall)]
        else:
            values = [n, "%.3g" % float(l1), short_exponent(float(energy)),
                      short_exponent(float(momentum)), steps, "%.2f" % float(wall)]
        rows[(case, interaction, integrator)] = values
    return rows


def main():
    messages, doc, names = sys.argv[1], sys.argv[2], set(sys.argv[3:])
    rows = rows_of(messages)
    out, changed = [], 0
    for line in open(doc):
        cells = line.rstrip("\n").split("|")
        if len(cells) == 12 and cells[2].strip() in names:
            key = (cells[1].strip(), cells[2].strip(), cells[3].strip())
            if key in rows:
                new = "|".join(cells[:4] + [" %s " % v if v else " " for v in rows[key]] +
                               cells[10:]) + "\n"
                changed += new != line
                line = new
        out.append(line)
    open(doc, "w").writelines(out)
    print("rows changed:", changed)


if __name__ == "__main__":
    main()

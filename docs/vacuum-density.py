#!/usr/bin/env python3
"""Compares each particle's continuity density with the kernel sum of its neighbours in a 3D
state written by hvsph (a .vtu of a snapshot or last_good.vtu, binary or ascii), for the known limit
of docs/stability.md ("A known limit: gas expanding freely into vacuum in 3D"). Usage:
  hvsph-run examples/scenes/gas-sphere-vacuum.json --output-dir gas-sphere
  python3 docs/vacuum-density.py gas-sphere/last_good.vtu
The kernel sum is sum_j m_j W(r_ij, h_i) with the cubic B-spline of seed eq. (17) in 3D
(beta = pi h^3), j = i included. Prints the particle of lowest continuity / kernel-sum ratio, its
neighbours within 2 h_i and their density range, and the lowest density of the state.
Standard library only; O(N^2), a few seconds for the scene's 4224 particles.
"""
import math
import re
import struct
import sys


def arrays(path):
    """Every DataArray of the file, by name, as lists of floats: ascii text, or raw binary
    appended data (write_vtu's default: a UInt64 byte count, then the values)."""
    data = open(path, "rb").read()
    block = data.find(b'<AppendedData encoding="raw">')
    base = data.find(b"_", block) + 1 if block >= 0 else -1
    head = data[:block].decode() if block >= 0 else data.decode()
    order = "<" if 'byte_order="LittleEndian"' in head else ">"
    codes = {"Float64": "d", "Int64": "q", "Int32": "i", "UInt32": "I", "UInt8": "B"}
    found = {}
    for m in re.finditer(r'<DataArray([^>]*?)(/?)>([^<]*)', head):
        attributes = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        name = attributes["Name"]
        if attributes.get("format") == "appended":
            at = base + int(attributes["offset"])
            (size,) = struct.unpack_from(order + "Q", data, at)
            code = codes[attributes["type"]]
            count = size // struct.calcsize(code)
            found[name] = [float(v) for v in struct.unpack_from(f"{order}{count}{code}", data, at + 8)]
        else:
            found[name] = [float(v) for v in m.group(3).split()]
    return found


def kernel(r, h):
    q = r / h
    beta = math.pi * h ** 3
    if q < 1.0:
        return (1.0 - 1.5 * q * q + 0.75 * q ** 3) / beta
    if q < 2.0:
        return 0.25 * (2.0 - q) ** 3 / beta
    return 0.0


def main(path):
    a = arrays(path)
    flat = a["Points"]
    x = [flat[3 * k:3 * k + 3] for k in range(len(flat) // 3)]
    rho, m, h, ids = a["density"], a["mass"], a["smoothing_length"], a["id"]
    n = len(x)
    worst, worst_i, worst_sum = math.inf, 0, 0.0
    for i in range(n):
        xi, hi = x[i], h[i]
        total = 0.0
        for j in range(n):
            r = math.dist(xi, x[j])
            if r < 2.0 * hi:
                total += m[j] * kernel(r, hi)
        if rho[i] / total < worst:
            worst, worst_i, worst_sum = rho[i] / total, i, total
    i = worst_i
    near = [j for j in range(n) if j != i and math.dist(x[i], x[j]) < 2.0 * h[i]]
    print(f"{path}: {n} particles, lowest density {min(rho):.4g}")
    print(f"lowest continuity / kernel sum: particle id {int(ids[i])}, rho {rho[i]:.4g}, "
          f"kernel sum {worst_sum:.4g} (ratio {worst:.3g}), h {h[i]:.4g}")
    print(f"  {len(near)} neighbours within 2h, densities {min(rho[j] for j in near):.4g} "
          f"to {max(rho[j] for j in near):.4g}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

"""The MPI domain's scaling on paper (docs/performance.md, "Across ranks: a model"):

    python3 docs/mpi-model.py

Time of a step of the 3D debris cloud of N particles on P ranks, each of n = N/P particles in a
cube-like share (Zoltan's bisection), from what bench/mpi-scaling.sh measured on this machine
(the constants below, each with its measurement) and two assumed network figures:

    T(N, P) = c (n + beta H) + E (t_p2p + t_reduce + bytes / bandwidth)
    H       = faces k n^(2/3)                        halo particles of a share
    t_p2p   = rounds alpha Q                         point-to-point: a message (maybe empty) to
                                                     each of the Q ranks whose boxes are within
                                                     reach, and one from each
    t_reduce= reductions alpha log2 P
    bytes   = H (halo_bytes + refresh_bytes) + P box_bytes   (the boxes are allgathered)

and the efficiency T(N, 1) / (P T(N, P)), T(N, 1) = c N. Q is the largest count of neighbouring
shares when recursive coordinate bisection (Berger & Bokhari 1987, IEEE Trans. Computers C-36(5);
Zoltan's RCB: each cut across the longest side, the parts split as evenly as they go) cuts a cube
of uniform density into P boxes, two boxes neighbours when their gap is below the halo's reach
(k particle spacings): 26 for an interior box of a conforming grid of boxes (6 faces, 12 edges,
8 corners).
"""
import math

# measured (bench/mpi-scaling.sh, 3D 4-1289 at 0.4 mm, 15 328 particles, 1 thread a rank)
c = 2.404 / 40 / 15328       # s per particle-step, one rank, fastest mode (SSP-RK2: 2 evaluations)
t_two = 1.333 / 40           # s per step on 2 ranks, 7664 particles and 1184 halo each
n_two, h_two = 7664, 1184
beta = (t_two / c - n_two) / h_two  # what a halo particle costs, against an owned one
k = h_two / n_two ** (2 / 3)  # halo particles per face of a share, over n^(2/3) (one cut face)
halo_bytes = 87              # the fields of a halo particle in 3D (x, v, m, rho, e, h, material, held, id)
refresh_bytes = 9            # the hybrid density's refresh: rho and the summed flag
evaluations = 2              # a step's rate evaluations (SSP-RK2)
rounds = 3                   # message rounds an evaluation: the halo (every field packed in one
                             # message a rank), 2 refreshes (rho, the summed flag)
reductions = 3               # the boxes, the fault check, the time step (a step's, counted here)
box_bytes = 7 * 8            # a rank's box and largest reach, allgathered each evaluation
faces = 6                    # an interior share has six neighbours' faces

# assumed (a cluster's interconnect, not measured here)
alpha = 2e-6                 # s, latency of one message
bandwidth = 10e9             # bytes/s a rank


def rcb_boxes(parts, lower=(0.0, 0.0, 0.0), upper=(1.0, 1.0, 1.0)):
    """The boxes of a unit cube cut into `parts` by recursive coordinate bisection."""
    if parts == 1:
        return [(lower, upper)]
    d = max(range(3), key=lambda axis: upper[axis] - lower[axis])
    left = parts // 2
    cut = lower[d] + (upper[d] - lower[d]) * left / parts
    left_upper = tuple(cut if axis == d else upper[axis] for axis in range(3))
    right_lower = tuple(cut if axis == d else lower[axis] for axis in range(3))
    return rcb_boxes(left, lower, left_upper) + rcb_boxes(parts - left, right_lower, upper)


def squared_gap(a, b):
    """The squared distance between boxes a and b (0 where they touch), as MpiDomain computes it."""
    return sum(max(a[0][d] - b[1][d], b[0][d] - a[1][d], 0.0) ** 2 for d in range(3))


def neighbour_ranks(N, P):
    """The mean and the largest count of other boxes within the halo's reach, P boxes of N/P."""
    boxes = rcb_boxes(P)
    reach = k * N ** (-1 / 3)  # k spacings of a cube of N particles
    counts = [sum(1 for j, b in enumerate(boxes) if j != i and squared_gap(a, b) < reach * reach)
              for i, a in enumerate(boxes)]
    return sum(counts) / P, max(counts)


def step_time(N, P, Q):
    n = N / P
    if P == 1:
        return c * n, 0.0, 0.0
    H = faces * k * n ** (2 / 3)
    compute = c * (n + beta * H)
    comm = evaluations * (rounds * alpha * Q + reductions * alpha * math.log2(P)
                          + (H * (halo_bytes + refresh_bytes) + P * box_bytes) / bandwidth)
    return compute + comm, compute, comm


print(f"measured: c = {c * 1e6:.2f} us per particle-step, beta = {beta:.2f}, k = {k:.2f} per face")
print(f"assumed: latency {alpha * 1e6:.0f} us, bandwidth {bandwidth / 1e9:.0f} GB/s a rank")
print("neighbour ranks of the model's cube of 125 000 particles (bench/mpi-scaling.sh measures the "
      "Sedov lattice's):", "; ".join(f"{P} ranks {mean:.1f}, {most}" for P in (4, 8, 16, 32, 64)
                                     for mean, most in [neighbour_ranks(125000, P)]) + "\n")
print("| particles | ranks | particles a rank | halo / owned | neighbour ranks: mean, most | compute ms a step | communication ms a step | efficiency |")
print("|---|---|---|---|---|---|---|---|")
for N in (1e6, 1e7, 1e8):
    for P in (64, 128, 256, 512, 1024):
        mean_q, most_q = neighbour_ranks(N, P)
        total, compute, comm = step_time(N, P, most_q)  # the interior share sets the step
        n = N / P
        H = faces * k * n ** (2 / 3)
        efficiency = c * N / (P * total)
        print(f"| {N:.0e} | {P} | {n:.0f} | {H / n:.2f} | {mean_q:.1f}, {most_q} | {compute * 1e3:.1f} | {comm * 1e3:.2f} | {efficiency:.2f} |")

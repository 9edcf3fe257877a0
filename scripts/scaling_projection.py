#!/usr/bin/env python3
# The projection of docs/scaling.md section 3: a step on the heaviest rank of 1e7 particles in 1e4
# cavities (and in one) at 64 and 1 024 ranks, from the measured particle-step cost c_p and
# structure cost c_n (seconds) and an assumed network (alpha, beta below).
#   scripts/scaling_projection.py C_P C_N      e.g. 3.3e-8 3.1e-8
# measured here: seconds per particle-step on one core, seconds per structural-node-step
import math, sys
c_p = float(sys.argv[1]); c_n = float(sys.argv[2])
alpha = 1.5e-6   # s, small-message MPI latency on a typical InfiniBand cluster
beta = 12e9      # B/s, link bandwidth (HDR 100 Gb/s)
force_share = 0.76  # of c_n: the nodes' forces (split among ranks); the rest, drift and kick, every rank does
def allreduce(P, nbytes=24):  # recursive doubling
    return 2 * alpha * math.log2(P) + nbytes * math.log2(P) / beta
def allgatherv(P, total):   # recursive doubling / Bruck
    return alpha * math.log2(P) + total / beta
N = 1e7
d = 1.0  # sphere diameter (the unit of length below)
print("| cavities | ranks | particles on the heaviest rank | ghosts | its particles (ms) | structure (ms) | communication (us) | step (ms) | speedup (efficiency) |")
print("|---|---|---|---|---|---|---|---|---|")
for cav in (1e4, 1):
  for P in (64, 1024):
    nodes = cav + 1
    t1 = N * c_p + nodes * c_n
    t_struct = nodes * c_n * (1 - force_share) + nodes * c_n * force_share / P
    t_comm = 2 * allreduce(P) + allgatherv(P, 24 * cav)  # the drift's and the step end's, the cavities' forces
    if nodes >= 500:
      t_comm += allgatherv(P, 24 * nodes)  # the split structure's accelerations
    ghosts = 0
    if cav >= P:
      held = math.ceil(cav / P)
      per_rank = held * (N / cav)          # the heaviest rank's particles
    else:
      # One cube of spheres (packing 0.6) split in slabs of whole cell layers (cell 1.3 d):
      # at most one slab per layer; an inner slab keeps the spheres within 1.3 d of its two cuts as
      # ghosts and computes their pairs twice; every wall force travels to every rank.
      side = (N * math.pi / 6 / 0.6) ** (1 / 3) * d
      layers = int(side / (1.3 * d))
      slabs = min(P, layers)
      per_rank = N / slabs
      ghosts = min(2 * (side / d) ** 2 * 1.3 * 0.6 * 6 / math.pi, N - per_rank)
      wall_contacts = 5 * (side / d) ** 2 * 0.9  # floor and four sides
      t_comm += 2 * alpha + ghosts * 72 / beta + allgatherv(P, 4 * P) + allgatherv(P, 28 * wall_contacts)
    t_comp = per_rank * c_p + ghosts * c_p / 2
    t = t_comp + t_struct + t_comm
    print(f"| {cav:g} | {P} | {per_rank:.0f} | {ghosts:.0f} | {t_comp*1e3:.3f} | {t_struct*1e3:.3f} | {t_comm*1e6:.0f} | {t*1e3:.3f} | {t1/t:.0f} ({t1/t/P*100:.0f} %) |")

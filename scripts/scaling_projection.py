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
def allreduce(P, nbytes=24):  # recursive doubling
    return 2 * alpha * math.log2(P) + nbytes * math.log2(P) / beta
def allgatherv(P, total):   # recursive doubling / Bruck
    return alpha * math.log2(P) + total / beta
N = 1e7
for cav in (1e4, 1):
  for P in (64, 1024):
    nodes = cav + 1
    held = math.ceil(cav / P) if cav >= P else 1
    per_rank = held * (N / cav)          # the heaviest rank's particles
    t_comp = per_rank * c_p
    t_struct = nodes * c_n
    t_comm = 2 * allreduce(P) + allgatherv(P, 24 * cav)
    t = t_comp + t_struct + t_comm
    t1 = N * c_p + nodes * c_n
    t_split = t_comp + t_struct / P + t_comm   # if the structure were split too
    print(f"| {cav:g} | {P} | {per_rank:.0f} | {t_comp*1e3:.3f} | {t_struct*1e3:.3f} | {t_comm*1e6:.0f} | {t*1e3:.3f} | {t1/t:.0f} ({t1/t/P*100:.0f} %) | {t1/t_split:.0f} ({t1/t_split/P*100:.0f} %) |")

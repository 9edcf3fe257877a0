*KEYWORD
*TITLE
Figure 6(c): beam with 64 steel spheres of 0.0625 in at random in the Table 1 cavity (stepped sweep)
$ ---------------------------------------------------------------------------------------------
$ Reproduces the paper's Figure 6 prediction for the beam's damper "with the single steel
$ sphere replaced with (64) 0.0625 inch diameter steel spheres": the beam of Figure 6(a)
$ carrying a cavity with 64 small spheres placed at random, driven by the same stepped sweep.
$ The paper's two measured sets for this damper, "ss003a" (frequency increasing) and "ss004a"
$ (decreasing), are the DOWN = 0 and DOWN = 1 runs; the paper suspects friction behind their
$ difference, and its predictions had none (FRIC = 0 here by default, -D FRIC=1 for MU = 0.3).
$ Units: in, lbf-s^2/in, s (force lbf, stress psi).
$   Spheres (paper): 64 of 0.0625 in, steel (0.283 lb/in^3 / 386.09 = 7.33e-4 lbf-s^2/in^4,
$     E 29.0e6 psi, nu 0.29; handbook), 9.370e-8 lbf-s^2/in each, 5.9968e-6 in all: the same
$     particle mass as the single 0.250 in sphere of Figure 6(b), since 64 x 0.0625^3 = 0.25^3.
$     Placed by *PARTICLE_GENERATE (SEED 6, nodes 101..164); they fall onto the cavity floor in
$     the first ~0.05 s of the 25 Hz step, where the beam hardly moves.
$   Cavity (ours): the paper's Table 1 cavity, 1.12776 cm D x 1.27 cm L = 0.444 in D x
$     0.500 in L, axis along z (the motion), centred on the tip node; it is the paper's own
$     housing for these spheres (its ring-down tests put 80 of them in it).  Volume 0.0774 in^3,
$     so the 64 fill 10.6 % and random placement is easy.  They do not fit in Figure 6(b)'s
$     0.255 in cavity: 62.8 % by volume, above the ~30 % at which random placement jams and
$     above any packing of spheres D/4.08 across in such a box (about 12 per layer, 4-5 layers).
$     -D CAV_D=... -D CAV_L=... try another (above ~0.33 in D = L the fill is under 30 %).
$     Walls: rigid bodies (*MAT_RIGID) with steel's contact stiffness.
$   Contact (ours) as in Figure 6(b): Hertz with restitution damping (NMODEL 2), COR 0.8;
$     FRIC 0 (default) or -D FRIC=1 for MU 0.3 on particle-particle and particle-wall contact,
$     Coulomb (TMODEL 1, the paper's eq. 6; -D TMODEL=3 for the Mindlin spring).
$   The beam (include/beam.k: M_TIP 9.1934e-5, K_BEAM 2.8260, ZETA 0.002, f1 27.904 Hz; the
$     spring preloaded by the weight of tip and spheres) and the sweep (include/sweep.k: AMPL
$     1.0e-3 lbf, 25 -> 30 Hz, NSTEP 30, -D DOWN=1 sweeps down) are those of Figure 6(a).
$   Impacts: near the mode the bed is thrown off the floor (tip above 1 g); held at 27.0 Hz
$     from rest the tip levelled at ~0.0185 in (1.4 g, against 0.075 in for the added mass of
$     Figure 6(d)) within ~0.75 s.
$   Cost and DWELL: the automatic step is 1.02e-7 s (Hertz contact time 5.12e-6 s / 50 at
$     the 31 in/s impact speed pdamp estimates from the sweep, 2 AMPL / C_BEAM; Rayleigh time
$     8.6e-7 s), i.e. 9.8e6 steps x 64 spheres = 6.3e8 particle-steps per simulated second.
$     pdamp managed 10.6 million particle-steps per second over the sweep (fewer while the bed
$     rests in contact, ~22 million while it is thrown about): ~47 s of CPU per simulated
$     second.  Figures 6(a), (b) and (d) hold each frequency 8 s; here that would be 240 s
$     simulated, over 3 hours.  DWELL = 1.0 s (27 cycles at 27 Hz, more than the ~0.75 s this
$     damper takes to level from rest) makes the 30-frequency sweep 30 s simulated, 2.93e8
$     steps: measured 1402 s of CPU, 1773 s (30 min) of wall time on this machine with its two
$     cores shared.  -D DWELL=0.5 halves that (~15 min); near the mode the levels agree with
$     DWELL = 1 to ~5 %.  Away from the mode, where the spheres rest, the beam's own transients
$     (time constant 3 s) are not fully settled in 1 s: just above the mode (27.4-28.3 Hz) the
$     default sweep's amplitudes differ from the added-mass ones by up to ~35 %, elsewhere by
$     up to ~17 % (mostly < 5 %).
$   Default run (DOWN 0, FRIC 0): a flat top of 0.015-0.018 in (1.1-1.35 g) from 26.72 to
$     27.41 Hz, highest 0.0181 in (1.34 g) at 26.897 Hz: a quarter of the added-mass peak
$     (0.0777 in, Figure 6(d)) and a third of the single sphere's (0.0542 in, Figure 6(b)).
$     The spheres dissipated 3.8e-3 lbf-in (half particle-particle, half particle-wall), the
$     beam's dashpot 1.8e-3; energy balance -5e-13 lbf-in.
$   history.csv: node 1 (tip; 1.rz the spheres' force on the cavity) and spheres 101, 132, 164
$     every 8.33e-4 s; energy.csv every 0.01 s (e_pp_*, e_pw_*: dissipation by mechanism).
$   build/pdamp run input_decks/paper/figure6c_64_spheres.k -o /tmp/fig6c
$   a short check: -D F1=26.6 -D F2=27.4 -D NSTEP=3 -D DWELL=0.5 (1.5 s simulated, 1-2 min)
$   faster: -D SFS=0.1 -D DTADAPT=1 (stiffness scaled, step from the measured speeds) played both
$     sweeps in 7.4 min instead of 30 (scripts/studies/figure6c_sweeps.sh; every dwell within the
$     runs' scatter of the default's, docs/studies.md 2.1)
$ ---------------------------------------------------------------------------------------------
*UNITS
in, lbf-s^2/in, s
*PARAMETER
$ seconds held at each frequency (ours; see above)
R DWELL   , 1.0
$ stiffness scaling of the contacts (SFS of *CONTACT_PARTICLE; 1 = the materials' moduli)
R SFS     , 1.0
$ 1: the step follows the spheres' measured impact speeds (DTADAPT of *CONTROL_PARTICLE; 0: fixed)
I DTADAPT , 0
$ spheres (paper): diameter [in], count; placement seed (ours)
R DIAM    , 0.0625
I N_PART  , 64
I SEED    , 6
$ cavity [in]: the paper's Table 1 cavity
R CAV_D   , 0.444
R CAV_L   , 0.500
$ steel (handbook, in-lbf-s)
R RO_ST   , 7.33e-4
R E_ST    , 29.0e6
R PR_ST   , 0.29
$ contact (ours): restitution; friction flag (0 off, the paper's predictions), coefficient, law
R COR     , 0.8
I FRIC    , 0
R MU      , 0.3
I TMODEL  , 1
*PARAMETER_EXPRESSION
R RADIUS  , DIAM/2
R M_CARRY, N_PART*RO_ST*4/3*pi*RADIUS**3
R MU_ON   , FRIC*MU
*INCLUDE
include/beam.k
include/sweep.k
*MAT_ELASTIC
$#     mid        ro         e        pr
         1    &RO_ST     &E_ST    &PR_ST
*MAT_RIGID
$#     mid        ro         e        pr
         2    &RO_ST     &E_ST    &PR_ST
*PART
steel spheres, 0.0625 in
$#     pid     secid       mid
         1         0         1
cavity wall (steel housing, rigid)
         2         0         2
*CAVITY_CYLINDER
$ cavid, nid, pid, xc, yc, zc, ax, ay, az
1, 1, 2, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
$ d, l
&CAV_D, &CAV_L
*PARTICLE_GENERATE
$#     pid     cavid         n    radius      seed      nid0
         1         1   &N_PART   &RADIUS     &SEED       101
$ three of the spheres are written to history.csv too (node 1 by include/sweep.k)
*DATABASE_HISTORY_NODE
$#     id1       id2       id3
       101       132       164
*CONTACT_PARTICLE
$#    fric     fricw    tmodel      gamt    nmodel       cor        kn       sfs
    &MU_ON    &MU_ON   &TMODEL       0.0         2      &COR                &SFS
*CONTROL_PARTICLE
$#    vmax      skin   dtadapt
       0.0       0.0  &DTADAPT
*END

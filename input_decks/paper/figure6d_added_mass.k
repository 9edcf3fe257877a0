*KEYWORD
*TITLE
Figure 6(d): beam with a lumped mass equal to the dampers' particle mass (stepped sweep)
$ ---------------------------------------------------------------------------------------------
$ Reproduces the paper's Figure 6 "predicted results for the beam with an added mass identical
$ to that of the two dampers": the beam of Figure 6(a) with the particles' mass lumped on the
$ tip (*ELEMENT_MASS), no cavity and no particles.
$ Units: in, lbf-s^2/in, s (force lbf).
$   Added mass: one 0.250 in steel sphere, RO_ST (4/3) pi (0.125)^3 = 5.9968e-6 lbf-s^2/in
$     (steel 0.283 lb/in^3 / 386.09 = 7.33e-4), the same as the 64 spheres of 0.0625 in
$     (64 x 0.0625^3 = 0.25^3); 6.52 % of M_TIP = 9.1934e-5.
$   Mode with the mass: f = 27.904 / sqrt(1.0652) = 27.036 Hz, zeta = 0.00194 (pdamp check
$     prints both).
$   The beam (include/beam.k) and the sweep (include/sweep.k) as for Figure 6(a): AMPL 1.0e-3
$     lbf, 25 -> 30 Hz, NSTEP 30, -D DOWN=1 to sweep down; the step nearest the mode, 27.069
$     Hz, has the steady amplitude 0.0774 in (5.80 g).
$   DWELL = 8 s (ours), as for Figure 6(a): time constant 1/(zeta w) = 3.0 s.  T_END = 240 s.
$   Time step: structural period / 200 = 1.85e-4 s: 1.3 million steps; measured 10 s of wall
$     time (4.8 s of CPU).
$   Default run: highest step 27.069 Hz, 0.0777 in (5.82 g; steady value 0.0774 in).
$   build/pdamp run input_decks/paper/figure6d_added_mass.k -o /tmp/fig6d
$ ---------------------------------------------------------------------------------------------
*UNITS
in, lbf-s^2/in, s
*PARAMETER
R DWELL   , 8.0
$ the sphere whose mass is added (paper: 0.250 in steel), steel density (in-lbf-s)
R DIAM    , 0.250
R RO_ST   , 7.33e-4
*PARAMETER_EXPRESSION
R M_CARRY , RO_ST*4/3*pi*(DIAM/2)**3
*INCLUDE
include/beam.k
include/sweep.k
*ELEMENT_MASS
$#   eid     nid            mass     pid
       2       1        &M_CARRY
*END

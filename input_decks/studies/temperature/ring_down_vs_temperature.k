*KEYWORD
*TITLE
Ring-down of a host with epoxy spheres against temperature (T set by -D T=...)
$ ---------------------------------------------------------------------------------------------
$ Particle damping against temperature with viscoelastic particles (the paper's motive: a
$ particle damper works at elevated temperature, where viscoelastic materials change).
$ A host (a lumped mass on a spring, 30 Hz, zeta 0.002 bare) carries a closed cylindrical
$ cavity with eight 8 mm spheres of a crosslinked epoxy; it starts displaced by U0 and is
$ released (*INITIAL_DISPLACEMENT_NODE).  The spheres' Maxwell-3 properties come from
$ *MAT_ADD_TEMPERATURE_CURVES read at the run temperature T of *CONTROL_TEMPERATURE.
$ Units: m, kg, s, degC (E in Pa).
$
$ One temperature:        pdamp run input_decks/studies/temperature/ring_down_vs_temperature.k -D T=145
$ All of temperatures.csv: pdamp batch input_decks/studies/temperature/ring_down_vs_temperature.k \
$                            --table input_decks/studies/temperature/temperatures.csv
$ Damping: history.csv, column 1.uz (the host); pdamp ringdown OUTDIR --node 1 --dof 3.
$
$ Sources and assumptions
$   Material: a crosslinked epoxy (a thermoset), so that the spheres stay solid above the
$     glass transition with a rubbery plateau (a thermoplastic would flow there).  Tg = 120 degC
$     (ours, typical of amine-cured epoxies: 100-180 degC).  RO 1200 kg/m^3.
$   E0 (the instantaneous, glassy modulus): 3.0 GPa at 20 degC (handbook range 2.5-3.5 GPa),
$     falling slowly to 2.6 GPa at Tg and 2.3 GPa at 200 degC (ours).
$   EINF (the rubbery plateau): 30 MPa at Tg (ours, typical 10-50 MPa for epoxies), scaled with
$     the absolute temperature as rubber elasticity says (E ~ T in K): 22.4 MPa at 20 degC,
$     36.1 MPa at 200 degC.  E0/EINF ~ 90.
$   TAU: time-temperature superposition with the WLF equation and its "universal" constants
$     (Williams, Landel & Ferry, J. Am. Chem. Soc. 77 (1955) 3701): log10 aT = -C1 (T - Tg) /
$     (C2 + T - Tg), C1 = 17.44, C2 = 51.6 K, referred to TAU(Tg) = 100 s (the relaxation time
$     conventionally taken at the calorimetric Tg).  So TAU falls by about a decade per 2.5-5 K
$     just above Tg: 1.3 ms at Tg+20, 39 us at Tg+30, 2.4 us at Tg+40, 42 ns at Tg+60.  Below Tg
$     the WLF law does not hold; the points at 20 and 100 degC (1e8 s, 1e4 s) are ours: any TAU
$     far above the contact time (~0.1 ms) gives the same nearly elastic, glassy impact.
$     pdamp interpolates linearly in TAU, so the points are 2.5 K apart where it falls steeply.
$   PR: 0.35 glassy, 0.36 at Tg, 0.45 at Tg+40 and above (ours; a rubber tends to 0.5, pdamp
$     takes PR < 0.5).
$   A single Maxwell-3 element is a one-time-constant caricature of a polymer's broad
$     relaxation spectrum: the damping peak it gives against T is narrower and higher than a
$     real epoxy's.  The impacts' contact time (Hertz, 8 mm sphere on steel at 0.3-1 m/s) is
$     53-68 us glassy and 0.3-0.4 ms rubbery, so the impacts are most lossy where TAU has
$     fallen through that range and somewhat below: Tg+25 to Tg+40 (measured below).
$   Housing: steel, a rigid wall (*MAT_RIGID) whose contact modulus follows E(T) of steel
$     (200 GPa at 20 degC, 190 GPa at 200 degC; handbook).  Friction: FRIC = 0.3 for
$     epoxy-epoxy and epoxy-steel at every T (ours: no temperature data, kept constant).
$   Host (ours): M = 0.05 kg, 30 Hz, zeta 0.002; the spheres are 5.1 % of it.  U0 = 1.5 mm:
$     5.4 g at release, so the spheres fly; the amplitude where they stop (1 g) is 0.28 mm.
$   Time step: automatic from the Hertz time at VMAX = 1 m/s with E0 at T (1.13 us at 145 degC;
$     the log says).  T_END = 1 s: about 0.9 million steps, 0.5 s of wall time on one core.
$
$ Measured (pdamp built from this tree, SEED 31; zeta from the log decrement of the host's
$ per-cycle amplitude (max - next min)/2 between release and 0.28 mm, where the spheres stop
$ flying; COR of one sphere dropped on the steel wall, from a separate one-sphere deck):
$     T [degC]      20    120    135    140    145    150    155    160    180
$     TAU [s]      1e8    100  1.2e-2 1.3e-3 2.0e-4 3.9e-5 8.9e-6 2.4e-6 4.2e-8
$     COR 0.3 m/s  1.000  1.000  0.997  0.973  0.845  0.449  0.041  0.198  0.961
$     COR 1 m/s    1.000  1.000  0.997  0.979  0.874  0.529  0.060  0.152  0.950
$     zeta        0.0200 0.0168 0.0214 0.0283 0.0115 0.0091 0.0093 0.0092 0.0223
$   (SEED 7 / 1234: zeta 0.0198 / 0.0201 at 20, 0.0219 / 0.0176 at 140, 0.0091 / 0.0094 at
$   150, 0.0090 / 0.0091 at 160.)  The damping does change with T, but not as the COR alone
$   suggests: where the impacts are most lossy (145-160 degC) the ring-down is slowest.  The
$   energy ledger shows why in part: at 20 degC the friction dissipates 2.8e-3 J and the
$   impacts nothing; at 150 degC the impacts 1.9e-3 J and the friction only 5.6e-4 J (our
$   reading, not checked further: dead spheres stop bouncing and sliding and ride with the
$   cavity).  A few spheres and one Maxwell element: read it as a demonstration of the
$   inputs, not as a design result.
$ ---------------------------------------------------------------------------------------------
*UNITS
m, kg, s
*PARAMETER
$ the run temperature [degC]: -D T=...
R T       , 145.0
$ host (ours)
R M_HOST  , 0.05
R F_HOST  , 30.0
R ZETA0   , 0.002
R U0      , 1.5e-3
R T_END   , 1.0
$ spheres: count, radius [m], placement seed; cavity D and L [m]
I N_PART  , 8
I SEED    , 31
R RADIUS  , 4.0e-3
R CAV_D   , 0.024
R CAV_L   , 0.024
*PARAMETER_EXPRESSION
R OMEGA   , 2*pi*F_HOST
R K_HOST  , M_HOST*OMEGA**2
R C_HOST  , 2*ZETA0*sqrt(K_HOST*M_HOST)
*CONTROL_TEMPERATURE
$#       t
        &T
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1         &M_HOST
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         3   &K_HOST   &C_HOST
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         0         1         1         1
$ ---- materials: the card values are those at 20 degC ----------------------------------------
*MAT_RIGID
$#     mid        ro         e        pr
         1    7850.0   200.0e9      0.30
*MAT_VISCOELASTIC_MAXWELL3
$#     mid        ro        e0      einf       tau        pr
         2    1200.0    3.0e09   22.4e06     1.0e8      0.35
*MAT_ADD_TEMPERATURE_CURVES
$#     mid       lce    lceinf     lctau      lcpr
         1        10
         2        11        12        13        14
*DEFINE_CURVE
$ steel: E [Pa] against T [degC]
10
20.0, 200.0e9
200.0, 190.0e9
*DEFINE_CURVE
$ epoxy: E0 [Pa]
11
20.0, 3.0e9
120.0, 2.6e9
140.0, 2.5e9
200.0, 2.3e9
*DEFINE_CURVE
$ epoxy: EINF [Pa], proportional to T in K
12
20.0, 22.4e6
200.0, 36.1e6
*DEFINE_CURVE
$ epoxy: TAU [s]; WLF from Tg = 120 degC up, ours below
13
20.0, 1.0e8
100.0, 1.0e4
120.0, 1.0000e+02
125.0, 2.8798e+00
130.0, 1.4751e-01
135.0, 1.1805e-02
140.0, 1.3443e-03
142.5, 5.0635e-04
145.0, 2.0328e-04
147.5, 8.6455e-05
150.0, 3.8747e-05
152.5, 1.8214e-05
155.0, 8.9434e-06
157.5, 4.5702e-06
160.0, 2.4226e-06
165.0, 7.5124e-07
170.0, 2.6141e-07
180.0, 4.2039e-08
190.0, 9.1312e-09
200.0, 2.5014e-09
*DEFINE_CURVE
$ epoxy: PR
14
20.0, 0.35
120.0, 0.36
160.0, 0.45
*PART
steel housing (rigid wall)
$#     pid     secid       mid
         1         0         1
epoxy spheres
         2         0         2
$ ---- cavity and spheres ----------------------------------------------------------------------
*CAVITY_CYLINDER
$ cavid, nid, pid, xc, yc, zc, ax, ay, az
1, 1, 1, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
$ d, l
&CAV_D, &CAV_L
*PARTICLE_GENERATE
$#     pid     cavid         n    radius      seed
         2         1   &N_PART   &RADIUS     &SEED
*CONTACT_PARTICLE
$#    fric     fricw    tmodel
       0.3       0.3         1
*CONTROL_PARTICLE
$#    vmax
       1.0
*LOAD_BODY_GRAVITY
$#      gx        gy        gz
       0.0       0.0     -9.81
*INITIAL_DISPLACEMENT_NODE
$#     nid        ux        uy        uz
         1       0.0       0.0       &U0
*CONTROL_TERMINATION
$#  endtim
    &T_END
*DATABASE_HISTORY_NODE
         1
*DATABASE_NODOUT
$#      dt
    2.5e-4
*DATABASE_GLSTAT
$#      dt
    1.0e-3
*END

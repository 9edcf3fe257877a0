*KEYWORD
*TITLE
Table 1 ring-down: SS-302 spheres in a 1.12776 cm D x 1.27 cm L cavity (row set by CONFIG)
$ ---------------------------------------------------------------------------------------------
$ The paper's Table 1 ("Preliminary ring down test configurations"): one cavity,
$ 1.12776 cm diameter x 1.27 cm long, holding SS-302 spheres, or an equivalent mass.
$ Select the row with -D CONFIG=k:
$
$   CONFIG  sphere dia. [cm]  N    paper's total mass [g]
$     0     (equiv. mass)     0    1.2253  (a lumped mass, no particles)
$     1     0.635             1    1.0539
$     2     0.555625          2    1.4121
$     3     0.47625           3    1.3339
$     4     0.396875          5    1.2865
$     5     0.3175           10    1.3174
$     6     0.238125         24    1.3338
$     7     0.15875          80    1.3174
$
$ SS-302: RO 7.86 g/cm^3 (handbook; the table's masses imply 7.861), E 193 GPa = 1.93e12 dyn/cm^2,
$ PR 0.29.  The run is a ring-down: the tip starts displaced by U0 and is released.
$ Settling first (-D T_SETTLE=0.3): the tip is held at U0 for T_SETTLE while the spheres (placed
$   at random, at rest) fall and come to rest on the cavity floor, then released; without it
$   (T_SETTLE = 0, the default) the spheres' fall is part of the ring-down.  With settling, analyse
$   from the release: pdamp ringdown OUTDIR --t0 0.3.
$   pdamp check input_decks/table1/table1.k -D CONFIG=7
$ ---------------------------------------------------------------------------------------------
*UNITS
cm, g, s
*PARAMETER
I CONFIG  , 7
$ stiffness scaling of the contacts (SFS of *CONTACT_PARTICLE; 1 = the materials' moduli)
R SFS     , 1.0
$ 1: the step follows the spheres' measured impact speeds (DTADAPT of *CONTROL_PARTICLE; 0: fixed)
I DTADAPT , 0
R U0      , 0.05
$ placement seed of the spheres (ours)
I SEED    , 2000
R T_END   , 2.0
R T_SETTLE, 0.0
*PARAMETER_EXPRESSION
R T_HOLD  , max(T_SETTLE, 1.0e-9)
I N_PART  , choose(CONFIG+1, 0, 1, 2, 3, 5, 10, 24, 80)
R DIAM    , choose(CONFIG+1, 0.635, 0.635, 0.555625, 0.47625, 0.396875, 0.3175, 0.238125, 0.15875)
R RADIUS  , DIAM/2
R ADDED   , choose(CONFIG+1, 1.2253, 0, 0, 0, 0, 0, 0, 0)
*INCLUDE
beam_and_cavity.k
$ The equivalent-mass row's lumped mass (zero for the particle rows).
*ELEMENT_MASS
$#   eid     nid            mass     pid
       2       1          &ADDED
*MAT_ELASTIC
$#     mid        ro         e        pr
         1      7.86   1.93e12      0.29
*PART
SS-302 spheres
$#     pid     secid       mid
         1         0         1
*PARTICLE_GENERATE
$#     pid     cavid         n    radius      seed
         1         1   &N_PART   &RADIUS     &SEED
*CONTACT_PARTICLE
$#    fric     fricw    tmodel      gamt    nmodel       cor        kn       sfs
       0.3       0.3         1                                              &SFS
*LOAD_BODY_GRAVITY
$#      gx        gy        gz
       0.0       0.0    -981.0
*INITIAL_DISPLACEMENT_NODE
$#     nid        ux        uy        uz
         1       0.0       0.0       &U0
$ The hold at U0 until T_HOLD (T_SETTLE, or a nanosecond: released at the first step).
*BOUNDARY_PRESCRIBED_MOTION_NODE
$#     nid       dof       vad      lcid        sf       vid     death     birth
         1         3         2        90       &U0         0   &T_HOLD       0.0
*DEFINE_CURVE
$#    lcid
        90
$#                 a                   o
                 0.0                 1.0
               1.0e6                 1.0
*CONTROL_TERMINATION
$#  endtim
    &T_END
*CONTROL_TIMESTEP
$#  dtinit    tssfac
       0.0       0.9
*CONTROL_PARTICLE
$#    vmax      skin   dtadapt
       0.0       0.0  &DTADAPT
*DATABASE_HISTORY_NODE
         1
*DATABASE_NODOUT
$#      dt
    1.0e-4
*DATABASE_GLSTAT
    1.0e-3
*DATABASE_VTK
$#      dt
    1.0e-2
*END

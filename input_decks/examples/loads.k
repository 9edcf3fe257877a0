*KEYWORD
$ ---------------------------------------------------------------------------------------------
$ loads.k: loads, curves and initial conditions, all on one model so that each is seen once
$ (a real test would use one or two of them).
$   *LOAD_BODY_GRAVITY          the acceleration itself: GZ = -9.81 pulls down (-z)
$   *LOAD_BODY_CENTRIFUGAL      the host sits 0.2 m from a z axis spinning at 600 rpm
$   *LOAD_NODE_SINE             2 N at 50 Hz along z for the first 0.1 s
$   *LOAD_NODE_SWEEP            a stepped sweep along x (20..200 Hz, 10 frequencies, 50 ms each)
$                               and a logarithmic sweep along y (200 down to 20 Hz over 0.5 s)
$   *LOAD_NODE_POINT            a 0.5 ms hammer tap from a *DEFINE_CURVE, and a decaying 80 Hz
$                               force from a *DEFINE_CURVE_FUNCTION (an expression of TIME)
$   *INITIAL_VELOCITY_NODE      one ball starts moving and spinning
$   *INITIAL_DISPLACEMENT_NODE  the host starts 0.5 mm up, at rest (a ring-down release)
$ Units: m, kg, s, N.  A 0.5 kg host with springs in x, y and z carries a 20 mm box of four
$ 4 mm steel balls.
$   pdamp check input_decks/examples/loads.k
$ ---------------------------------------------------------------------------------------------
*TITLE
Every load, curve and initial condition on one host (load keywords)
*UNITS
m, kg, s
*PARAMETER
R F_TAP   , 80.0
R TAU_TAP , 0.05
*NODE
$#   nid               x               y               z
       1           0.200             0.0             0.0
     101           0.195          -0.005          -0.007
     102           0.205          -0.005          -0.007
     103           0.195           0.005          -0.007
     104           0.205           0.005          -0.007
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1             0.5
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         1  1.9739e5     6.283
         2         1         2  1.9739e5     6.283
         3         1         3  4.9348e4     3.142
*MAT_RIGID
$#     mid        ro         e        pr
         1    7800.0   200.0e9      0.30
*MAT_ELASTIC
$#     mid        ro         e        pr
         2    7810.0   210.0e9      0.30
*PART
steel housing
1, 0, 1
steel balls, 4 mm
2, 0, 2
*CAVITY_BOX
$#   cavid       nid       pid      xmin      ymin      zmin      xmax      ymax      zmax
         1         1         1     0.190    -0.010    -0.010     0.210     0.010     0.010
*PARTICLE_SPHERE
$#     nid       pid    radius
       101         2    2.0e-3
       102         2    2.0e-3
       103         2    2.0e-3
       104         2    2.0e-3
$ ---- body loads ---------------------------------------------------------------------------
*LOAD_BODY_GRAVITY
$#      gx        gy        gz
       0.0       0.0     -9.81
$ 600 rpm = 62.832 rad/s about the z axis through the origin, with the Coriolis force
*LOAD_BODY_CENTRIFUGAL
$#   omega        xc        yc        zc        ax        ay        az  coriolis
    62.832       0.0       0.0       0.0       0.0       0.0       1.0         1
$ ---- nodal forces -------------------------------------------------------------------------
*LOAD_NODE_SINE
$#     nid       dof      ampl      freq     phase    tstart      tend
         1         3       2.0      50.0       0.0       0.0       0.1
*LOAD_NODE_SWEEP
$#     nid       dof      ampl        f1        f2      mode     dwell     nstep
         1         1       1.0      20.0     200.0         1      0.05        10
$ nid, dof, ampl, f1, f2, mode, dwell (nstep is only for a stepped sweep)
1, 2, 1.0, 200.0, 20.0, 3, 0.5
*LOAD_NODE_POINT
$#     nid       dof      lcid        sf
         1         3         1      50.0
         1         2         2       1.0
$ Curve 1: a half-sine hammer tap of unit height, 0.5 ms long, starting at t = 10 ms
$ (OFFA = 10 shifts it: value(t) = f(t/SFA - OFFA) with SFA = 1e-3, abscissas in ms).
*DEFINE_CURVE
$#    lcid      sidr       sfa       sfo      offa      offo
         1         0    1.0e-3       1.0      10.0       0.0
$#                 a                   o
                 0.0                 0.0
               0.125              0.7071
                0.25                 1.0
               0.375              0.7071
                 0.5                 0.0
$ Curve 2: a decaying sine; the function card is one line of the *PARAMETER_EXPRESSION grammar
$ with TIME and any parameter (here F_TAP and TAU_TAP from *PARAMETER above).
*DEFINE_CURVE_FUNCTION
$#    lcid      sidr       sfa       sfo      offa      offo
         2         0       1.0       0.5       0.0       0.0
exp(-TIME/TAU_TAP) * sin(2*pi*F_TAP*TIME)
$ ---- initial conditions -------------------------------------------------------------------
*INITIAL_VELOCITY_NODE
$#     nid        vx        vy        vz       vxr       vyr       vzr
       101       0.1       0.0       0.0       0.0       0.0      10.0
*INITIAL_DISPLACEMENT_NODE
$ nid, ux, uy, uz
1, 0.0, 0.0, 0.5e-3
*CONTROL_TERMINATION
$#  endtim
       1.0
*DATABASE_HISTORY_NODE
         1
*DATABASE_NODOUT
$#      dt
    1.0e-4
*END

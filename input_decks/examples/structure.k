*KEYWORD
$ ---------------------------------------------------------------------------------------------
$ structure.k: the structural keywords of pdamp's master-node model.
$   *NODE (fixed format 8/16/16/16), *ELEMENT_MASS, *ELEMENT_SPRING_GROUND, *ELEMENT_SPRING,
$   *BOUNDARY_SPC_NODE, *BOUNDARY_PRESCRIBED_MOTION_NODE driven by a *DEFINE_CURVE.
$
$ A shaker test of a housing with a tuned absorber, no particles (units: m, kg, s, N):
$   node 1  shaker armature, massless: x and y held by *BOUNDARY_SPC_NODE and z prescribed, so
$           all three translations are held and it counts as a structural node;
$   node 2  housing, 0.75 kg body + 0.05 kg accelerometer (two *ELEMENT_MASS on one node add up),
$           on a spring to the armature (60 Hz with 0.80 kg, zeta 1 %) and stiff lateral springs
$           to ground;
$   node 3  tuned absorber, 0.08 kg on a spring to the housing, also tuned to 60 Hz.
$ The armature gives a 1 mm raised-cosine bump, 10 ms long, then stays at the curve's last
$ value (0): a point curve holds its end values outside its points.
$   pdamp check input_decks/examples/structure.k
$ ---------------------------------------------------------------------------------------------
*TITLE
Shaker bump on a housing with a tuned absorber (structure keywords)
*UNITS
m, kg, s
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
       2             0.0             0.0            0.05
       3             0.0             0.0            0.08
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       2            0.75
       2       2            0.05
       3       3            0.08
$ Between two structural nodes: k = 0.80 (2 pi 60)^2, c = 2 (0.01) sqrt(k 0.80).
*ELEMENT_SPRING
$#     eid        n1        n2       dof         k         c
         1         1         2         3  1.1370e5     6.032
$ free format: the same card with commas
2, 2, 3, 3, 1.1370e4, 0.6032
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
        11         2         1     1.0e6      10.0
        12         2         2     1.0e6      10.0
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         0         1         1         1
$ nid, cid, dofx, dofy (the rest blank: free)
3, 0, 1, 1
$ The armature's displacement (VAD 2) along z: SF 1e-3 turns the curve's mm into m.
*BOUNDARY_PRESCRIBED_MOTION_NODE
$#     nid       dof       vad      lcid        sf       vid     death     birth
         1         3         2        10    1.0e-3         0       0.0       0.0
$ Curve 10: abscissas in ms (SFA = 1e-3 s per unit), ordinates in mm.
$ value(t) = SFO * (f(t/SFA - OFFA) + OFFO)
*DEFINE_CURVE
$#    lcid      sidr       sfa       sfo      offa      offo
        10         0    1.0e-3       1.0       0.0       0.0
$#                 a                   o
                 0.0                 0.0
                 1.0              0.0955
                 2.0              0.3455
                 3.0              0.6545
                 4.0              0.9045
                 5.0                 1.0
6.0, 0.9045
7.0, 0.6545
8.0, 0.3455
9.0, 0.0955
10.0, 0.0
*CONTROL_TERMINATION
$#  endtim    endcyc
       0.1         0
*DATABASE_HISTORY_NODE
$#     id1       id2       id3
         1         2         3
*DATABASE_NODOUT
$#      dt
    1.0e-4
*END

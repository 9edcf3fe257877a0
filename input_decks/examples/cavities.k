*KEYWORD
$ ---------------------------------------------------------------------------------------------
$ cavities.k: the three kinds of cavity.  A cavity is a contact surface linked to a master node
$ (a node with mass, or with all three translations held) and moves rigidly with it.
$   *CAVITY_CYLINDER            closed at both ends, true curvature; here with its axis along x
$   *CAVITY_BOX                 axis-aligned, given by its inner wall positions
$   *ELEMENT_SHELL + *CONSTRAINED_RIGID_SURFACE
$                               a faceted cavity: a closed cube of six quads (part 3) linked
$                               to master node 2; every edge is shared by exactly two facets
$ Explicit *PARTICLE_SPHERE balls sit inside each cavity without overlapping: pdamp check finds
$ the cavity that holds each sphere and refuses one that is in none.
$ Units: m, kg, s.  Steel housings, 4 mm steel balls.
$   pdamp check input_decks/examples/cavities.k
$ ---------------------------------------------------------------------------------------------
*TITLE
Cylinder, box and faceted cube cavities (cavity keywords)
*UNITS
m, kg, s
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
       2           0.070             0.0             0.0
$ corners of the 20 mm cube (the shell cavity), x 60..80 mm, y and z -10..10 mm
      11           0.060          -0.010          -0.010
      12           0.080          -0.010          -0.010
      13           0.080           0.010          -0.010
      14           0.060           0.010          -0.010
      15           0.060          -0.010           0.010
      16           0.080          -0.010           0.010
      17           0.080           0.010           0.010
      18           0.060           0.010           0.010
$ particle-centre nodes: 3 in the cylinder, 3 in the box, 3 in the cube
     101          -0.006             0.0             0.0
     102             0.0             0.0             0.0
     103           0.006             0.0             0.0
     201           0.025          -0.005         -0.0029
     202           0.030             0.0         -0.0029
     203           0.035           0.005         -0.0029
301, 0.068, 0.001, 0.0
302, 0.065, 0.005, -0.007
303, 0.075, -0.005, 0.007
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1             2.0
       2       2             0.5
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         3  1.2633e5     20.11
         2         2         3  3.1583e4     5.027
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         0         1         1         1
         2         0         1         1         0         1         1         1
*MAT_RIGID
$#     mid        ro         e        pr
         1    7800.0   200.0e9      0.30
*MAT_ELASTIC
$#     mid        ro         e        pr
         2    7810.0   210.0e9      0.30
*PART
steel housing (cylinder and box walls)
$#     pid     secid       mid
         1         0         1
steel balls, 4 mm
         2         0         2
steel cube (shell facets)
         3         0         1
$ ---- a cylinder along x: 10 mm inner diameter, 25 mm inner length, centred at the origin -----
*CAVITY_CYLINDER
$ Card 1 has nine fields (90 columns in fixed format), so it is written in free format here.
$ cavid, nid, pid, xc, yc, zc, ax, ay, az
1, 1, 1, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0
$#       d         l
    0.0100    0.0250
$ ---- a box 20 mm x 20 mm x 10 mm ------------------------------------------------------------
*CAVITY_BOX
$#   cavid       nid       pid      xmin      ymin      zmin      xmax      ymax      zmax
         2         1         1     0.020    -0.010    -0.005     0.040     0.010     0.005
$ ---- the cube: six quads, numbered so that their normals point out -------------------------
*ELEMENT_SHELL
$#   eid     pid      n1      n2      n3      n4
       1       3      11      14      13      12
       2       3      15      16      17      18
       3       3      11      12      16      15
       4       3      14      18      17      13
$ eid, pid, n1, n2, n3, n4
5, 3, 11, 15, 18, 14
6, 3, 12, 13, 17, 16
*CONSTRAINED_RIGID_SURFACE
$#   cavid       pid       nid
         3         3         2
*PARTICLE_SPHERE
$#     nid       pid    radius
       101         2    2.0e-3
       102         2    2.0e-3
       103         2    2.0e-3
       201         2    2.0e-3
       202         2    2.0e-3
       203         2    2.0e-3
301, 2, 2.0e-3
302, 2, 2.0e-3
303, 2, 2.0e-3
*CONTACT_PARTICLE
$#    fric     fricw
       0.3       0.3
*LOAD_BODY_GRAVITY
$#      gx        gy        gz
       0.0       0.0     -9.81
*PARAMETER
$ End time (-D T_END=... for a shorter run).
R T_END, 0.2
*CONTROL_TERMINATION
$#  endtim
    &T_END
*END

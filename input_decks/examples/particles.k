*KEYWORD
$ ---------------------------------------------------------------------------------------------
$ particles.k: the particle keywords.
$   *PARTICLE_SPHERE    one sphere per particle-centre node of *NODE; the sphere must lie in a
$                       cavity and must not overlap another (both checked by pdamp check)
$   *PARTICLE_GENERATE  N non-overlapping spheres placed at random in a cavity, the same SEED
$                       giving the same placement; RADMAX gives radii uniform in [RADIUS, RADMAX]
$   *CONTACT_PARTICLE   the contact laws: here the Mindlin-type tangential spring (TMODEL 3) and
$                       Hertz with restitution damping (NMODEL 2, COR 0.8)
$ Units: m, kg, s.  A 1 kg host on a 40 Hz spring carries a vertical 12 mm x 30 mm cylinder with a
$ stack of five 5 mm steel balls, and a 20 mm box of 40 glass beads, 3 to 4 mm in diameter.
$   pdamp check input_decks/examples/particles.k
$ ---------------------------------------------------------------------------------------------
*TITLE
A stack of steel balls and a box of glass beads (particle keywords)
*UNITS
m, kg, s
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
$ particle-centre nodes of the steel stack (on the cylinder's axis, 0.1 mm apart)
     101             0.0             0.0        -12.4e-3
     102             0.0             0.0         -7.3e-3
     103             0.0             0.0         -2.2e-3
$ free format: nid, x, y, z
104, 0.0, 0.0, 2.9e-3
105, 0.0, 0.0, 8.0e-3
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1             1.0
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         3  6.3165e4     5.027
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         0         1         1         1
*MAT_RIGID
$#     mid        ro         e        pr
         1    7800.0   200.0e9      0.30
*MAT_ELASTIC
$#     mid        ro         e        pr
         2    7810.0   210.0e9      0.30
$ soda-lime glass
*MAT_ELASTIC
$#     mid        ro         e        pr
         3    2500.0    63.0e9      0.22
*PART
steel housing
$#     pid     secid       mid
         1         0         1
steel balls, 5 mm
         2         0         2
glass beads, 3 to 4 mm
         3         0         3
*CAVITY_CYLINDER
$ cavid, nid, pid, xc, yc, zc, ax, ay, az
1, 1, 1, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
$#       d         l
    0.0120    0.0300
*CAVITY_BOX
$#   cavid       nid       pid      xmin      ymin      zmin      xmax      ymax      zmax
         2         1         1     0.030    -0.010    -0.010     0.050     0.010     0.010
*PARTICLE_SPHERE
$#     nid       pid    radius
       101         2    2.5e-3
       102         2    2.5e-3
       103         2    2.5e-3
104, 2, 2.5e-3
105, 2, 2.5e-3
$ 40 beads with radii uniform in [1.5, 2.0] mm; their nodes are numbered 1001..1040.
*PARTICLE_GENERATE
$#     pid     cavid         n    radius      seed      nid0    radmax
         3         2        40    1.5e-3         7      1001    2.0e-3
$ fric, fricw, tmodel, gamt, nmodel, cor
*CONTACT_PARTICLE
0.3, 0.2, 3, , 2, 0.8
*LOAD_BODY_GRAVITY
$#      gx        gy        gz
       0.0       0.0     -9.81
*CONTROL_TERMINATION
$#  endtim
       0.5
*END

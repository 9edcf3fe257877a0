*KEYWORD
*TITLE
Regression: Haff-Werner friction (TMODEL 2) in a box on a host driven by a sine force
$ ---------------------------------------------------------------------------------------------
$ A small deck for tests/regression (no shipped deck has TMODEL 2: the decks with a &TMODEL
$ parameter fix GAMT = 0, which TMODEL 2 refuses).
$ Units: m, kg, s.  A 0.5 kg host on a 50 Hz spring (z; x and y held) carries a 20 mm box of
$ 20 steel balls of 4 mm (*PARTICLE_GENERATE, seed 5, nodes 2..21): Hertz from *MAT_ELASTIC
$ (NMODEL 1) for particle-particle and particle-wall contact, friction 0.3 / 0.25 regularised
$ with viscous friction GAMT (T_v = m / (7 GAMT) = 7.5e-4 s for GAMT 0.05, far above the
$ contact step).  *LOAD_NODE_SINE: AMPL 20 N at 40 Hz, about 7 g of host acceleration, so the
$ balls are thrown about and hit each other, the floor and the lid.  Gravity -z.
$   pdamp run tests/regression/decks/tmodel2_box_sine.k -o /tmp/tmodel2
$ ---------------------------------------------------------------------------------------------
*UNITS
m, kg, s
*PARAMETER
R T_END   , 0.2
I TMODEL  , 2
R GAMT    , 0.05
R AMPL    , 20.0
R FREQ    , 40.0
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1             0.5
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         3  4.9348e4     3.142
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         0         1         1         1
*MAT_RIGID
$#     mid        ro         e        pr
         1    7800.0   200.0e9      0.30
*MAT_ELASTIC
$#     mid        ro         e        pr
         2    7810.0   210.0e9      0.30
*PART
steel housing
$#     pid     secid       mid
         1         0         1
steel balls, 4 mm
         2         0         2
*CAVITY_BOX
$#   cavid       nid       pid      xmin      ymin      zmin      xmax      ymax      zmax
         1         1         1    -0.010    -0.010    -0.010     0.010     0.010     0.010
*PARTICLE_GENERATE
$#     pid     cavid         n    radius      seed
         2         1        20    2.0e-3         5
*CONTACT_PARTICLE
$#    fric     fricw    tmodel      gamt    nmodel
       0.3      0.25   &TMODEL     &GAMT         1
*LOAD_BODY_GRAVITY
$#      gx        gy        gz
       0.0       0.0     -9.81
*LOAD_NODE_SINE
$#     nid       dof      ampl      freq
         1         3     &AMPL     &FREQ
*CONTROL_TERMINATION
$#  endtim
    &T_END
*DATABASE_HISTORY_NODE
$#     id1       id2       id3
         1         2        21
*DATABASE_NODOUT
$#      dt
    2.0e-3
*DATABASE_GLSTAT
$#      dt
    2.0e-3
*END

*KEYWORD
$ ---------------------------------------------------------------------------------------------
$ temperature.k: a run at elevated temperature.
$   *CONTROL_TEMPERATURE         the run's uniform temperature T (here 120, in degC: the unit is
$                                the one the curves' abscissas use)
$   *MAT_ADD_TEMPERATURE_CURVES  MID, then curve ids for E (E0 of a Maxwell3 material), EINF,
$                                TAU and PR against temperature; 0 keeps the card's value
$   *CONTACT_PARTICLE card 2     LCFRIC, LCFRICW: friction against temperature
$   *DEFINE_CURVE                abscissa = temperature, ordinate = the property
$ The values at T replace the card values before anything uses them: the time step, the
$ contact coefficients and the summary (pdamp check prints them with the card values beside).
$ Between points a curve is linear; outside them its end value holds (with a warning).
$ Units: m, kg, s, degC (E in Pa).  A 0.5 kg steel housing on a 50 Hz spring carries a 20 mm box
$ of ten 5 mm polymer balls.  The polymer is illustrative: glassy modulus E0 falling slowly,
$ rubbery EINF rising slowly, TAU falling steeply above its glass transition (about 100 degC).
$   pdamp check input_decks/examples/temperature.k
$   pdamp check input_decks/examples/temperature.k -D T=20
$ ---------------------------------------------------------------------------------------------
*TITLE
Polymer balls in a steel housing at elevated temperature (temperature keywords)
*UNITS
m, kg, s
*PARAMETER
R T       , 120.0
*CONTROL_TEMPERATURE
$#       t
        &T
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1             0.5
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         3  4.9348e4     1.571
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         0         1         1         1
$ ---- materials: the card values are those at 20 degC -----------------------------------------
*MAT_RIGID
$#     mid        ro         e        pr
         1    7850.0   200.0e9      0.30
*MAT_VISCOELASTIC_MAXWELL3
$#     mid        ro        e0      einf       tau        pr
         2    1190.0    3.0e09    3.0e06     1.0e6      0.35
$ The steel wall's contact modulus against temperature; the polymer's E0, EINF, TAU and PR.
*MAT_ADD_TEMPERATURE_CURVES
$#     mid       lce    lceinf     lctau      lcpr
         1        10
         2        11        12        13        14
*DEFINE_CURVE
$ steel: E [Pa] against T [degC]
10
20.0, 200.0e9
300.0, 186.0e9
*DEFINE_CURVE
$ polymer: E0 (glassy) [Pa]
11
20.0, 3.0e9
100.0, 2.2e9
200.0, 1.6e9
*DEFINE_CURVE
$ polymer: EINF (rubbery) [Pa]
12
20.0, 3.0e6
200.0, 4.5e6
*DEFINE_CURVE
$ polymer: TAU [s]; SFO 1e-6 puts the ordinates in microseconds
$#    lcid      sidr       sfa       sfo
        13         0       1.0    1.0e-6
20.0, 1.0e12
100.0, 1.0e8
110.0, 1.0e5
120.0, 3.0e3
130.0, 1.5e2
140.0, 2.0e1
160.0, 0.5
*DEFINE_CURVE
$ polymer: PR
14
20.0, 0.35
100.0, 0.38
160.0, 0.45
*DEFINE_CURVE
$ friction polymer-polymer and polymer-steel against T
20
20.0, 0.30
160.0, 0.60
*DEFINE_CURVE
21
20.0, 0.25
160.0, 0.50
$ ---- parts, cavity, particles -----------------------------------------------------------------
*PART
steel housing (rigid wall)
$#     pid     secid       mid
         1         0         1
polymer balls, 5 mm
2, 0, 2
*CAVITY_BOX
$#   cavid       nid       pid      xmin      ymin      zmin      xmax      ymax      zmax
         1         1         1    -0.010    -0.010    -0.010     0.010     0.010     0.010
*PARTICLE_GENERATE
$#     pid     cavid         n    radius      seed
         2         1        10    2.5e-3        12
*CONTACT_PARTICLE
$#    fric     fricw    tmodel      gamt    nmodel       cor
       0.3      0.25         1
$#  lcfric   lcfricw
        20        21
*LOAD_BODY_GRAVITY
$#      gx        gy        gz
       0.0       0.0     -9.81
*INITIAL_DISPLACEMENT_NODE
$#     nid        ux        uy        uz
         1       0.0       0.0     0.002
*CONTROL_TERMINATION
$#  endtim
       0.2
*END

*KEYWORD
$ ---------------------------------------------------------------------------------------------
$ Shared by every Table 1 deck: the cantilevered aluminium beam's first bending mode as the
$ paper's master cavity node (lumped mass on a damped spring to ground, Figure 5), and the
$ cylindrical cavity of Table 1 linked to it.  Units: cm, g, s (force in dyn).
$
$ The beam (our choice; the paper does not give it): 6061-T6 aluminium, RO 2.70 g/cm^3,
$ E 68.9 GPa = 6.89e11 dyn/cm^2, 30.48 cm (12 in) long, 2.54 cm (1 in) wide, 0.3175 cm (1/8 in)
$ thick, so m_beam = 66.37 g and, for the first cantilever mode (beta L = 1.8751),
$ f1 = (1.8751^2 / 2 pi) sqrt(EI / (rho A L^4)) = 27.89 Hz.
$ Modal (tip) mass 0.2427 m_beam = 16.107 g; stiffness k = m w1^2 = 4.9457e5 dyn/cm
$ (3EI/L^3 = 4.9451e5 agrees to 0.01 %); damping zeta = 0.002 of a bare aluminium beam
$ (c = 2 zeta sqrt(k m) = 11.29 dyn s/cm).
$ The equivalent-mass case adds ADDED_MASS to the tip (0 for the particle sets).
$ ---------------------------------------------------------------------------------------------
*PARAMETER
R M_TIP   , 16.107
R K_BEAM  , 4.9457e5
R C_BEAM  , 11.29
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1          &M_TIP
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         3   &K_BEAM   &C_BEAM
$ The beam moves only in bending (z); the other two translations are held.
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         0         1         1         1
$ ---- cavity: 1.12776 cm diameter x 1.27 cm long (Table 1), axis along the motion -------------
*MAT_RIGID
$#     mid        ro         e        pr
         2      7.86   1.93e12      0.29
*PART
cavity wall (steel housing, rigid)
$#     pid     secid       mid
         2         0         2
*CAVITY_CYLINDER
$ cavid, nid, pid, xc, yc, zc, ax, ay, az
1, 1, 2, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
$ d, l
1.12776, 1.27
*END

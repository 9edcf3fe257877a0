*KEYWORD
$ ---------------------------------------------------------------------------------------------
$ Shared by the Figure 6 decks: the cantilevered aluminium beam's first bending mode as the
$ paper's master cavity node (Figure 5: "a lumped mass (at the master cavity node) attached to a
$ damped spring-to-ground element ... chosen to simulate the undamped beam").
$ Units: in, lbf-s^2/in, s (force lbf).
$
$ The beam (our choice; the paper does not give it; the same beam as
$ input_decks/table1/beam_and_cavity.k, which states it in cm-g-s): 6061-T6 aluminium,
$ 12 in long, 1 in wide, 0.125 in thick, clamped at the root, bending along z.
$   RO  0.0975 lb/in^3 / 386.09 = 2.5253e-4 lbf-s^2/in^4 (handbook; 2.70 g/cm^3 in table1)
$   E   10.0e6 psi (handbook; 68.9 GPa = 9.99e6 psi in table1)
$   m_beam = RO b h L = 3.7880e-4 lbf-s^2/in (table1: 66.37 g = 3.790e-4; 0.05 % apart)
$   I = b h^3 / 12 = 1.6276e-4 in^4, EI = 1627.6 lbf-in^2
$   f1 = (1.8751^2 / 2 pi) sqrt(EI / (RO b h L^4)) = 27.904 Hz (beta L = 1.8751, first
$        cantilever mode; table1: 27.89 Hz), w1 = 175.33 rad/s
$   modal (tip) mass  M_TIP = 0.2427 m_beam = 9.1934e-5 lbf-s^2/in
$   stiffness         K_BEAM = M_TIP w1^2 = 2.8260 lbf/in (3EI/L^3 = 2.8257 agrees to 0.01 %)
$   damping           ZETA = 0.002 (our choice, a bare aluminium beam; as in table1),
$                     C_BEAM = 2 ZETA sqrt(K_BEAM M_TIP) = 6.4474e-5 lbf-s/in
$ The values are computed below by *PARAMETER_EXPRESSION from these inputs (-D ZETA=... works);
$ `pdamp check` lists them.
$ The node moves only along z: x, y and the rotations are held (SPC).
$
$ Gravity (-z, 386.09 in/s^2): the beam is taken horizontal with its bending vertical (the
$ usual shaker setup of Figure 4), so the particles are pulled onto the cavity floor along the
$ motion.  Gravity on the tip mass would make the sweep start with a free vibration of
$ g/w1^2 = 0.0126 in (1 g of acceleration, decaying over 1/(ZETA w1) = 2.9 s) about the sagged
$ position; a constant upward force equal to the weight of everything the tip carries,
$ (M_TIP + M_CARRY) g, holds the spring's unloaded position as the equilibrium instead (a
$ preloaded spring).  M_CARRY (the added mass or the particles' mass) is set by each deck.
$ ---------------------------------------------------------------------------------------------
*PARAMETER
$ beam geometry [in] and material (in-lbf-s), modal constants
R L_BEAM  , 12.0
R B_BEAM  , 1.0
R H_BEAM  , 0.125
R RO_AL   , 2.5253e-4
R E_AL    , 10.0e6
R BETA_L  , 1.8751
R MODAL_MF, 0.2427
R ZETA    , 0.002
R G       , 386.09
*PARAMETER_EXPRESSION
R M_BEAM  , RO_AL*B_BEAM*H_BEAM*L_BEAM
R EI_BEAM , E_AL*B_BEAM*H_BEAM**3/12
R F1_BEAM , BETA_L**2/(2*pi)*sqrt(EI_BEAM/(RO_AL*B_BEAM*H_BEAM*L_BEAM**4))
R W1_BEAM , 2*pi*F1_BEAM
R M_TIP   , MODAL_MF*M_BEAM
R K_BEAM  , M_TIP*W1_BEAM**2
R C_BEAM  , 2*ZETA*sqrt(K_BEAM*M_TIP)
R W_TIP   , (M_TIP+M_CARRY)*G
R MG      , -G
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1          &M_TIP
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         3   &K_BEAM   &C_BEAM
$ The beam moves only in bending (z); the other translations and the rotations are held.
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         1         0         1         1         0         1         1         1
*LOAD_BODY_GRAVITY
$#      gx        gy        gz
       0.0       0.0       &MG
$ The spring's preload: a constant upward force W_TIP = (M_TIP + M_CARRY) g (curve 90 = 1).
*LOAD_NODE_POINT
$#     nid       dof      lcid        sf
         1         3        90    &W_TIP
*DEFINE_CURVE
$#    lcid      sidr       sfa       sfo      offa      offo
        90         0       1.0       1.0       0.0       0.0
$#                 a                   o
                 0.0                 1.0
                 1.0                 1.0
*END

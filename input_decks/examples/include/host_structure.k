*KEYWORD
$ ---------------------------------------------------------------------------------------------
$ Included by ../control_and_parameters.k (not a deck of its own: it uses that deck's
$ parameters M_HOST, K_HOST and C_HOST).  The host: one node with a lumped mass.
$ It includes host_spring.k in turn; an include is found relative to the file that names it,
$ so this one is looked for here, in include/.
$ ---------------------------------------------------------------------------------------------
*NODE
$#   nid               x               y               z
       1             0.0             0.0             0.0
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1         &M_HOST
*INCLUDE
host_spring.k
*END

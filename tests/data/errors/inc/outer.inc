$ Included by error_in_nested_include.k; includes inner.inc from this folder.
*NODE
       1             0.0             0.0             0.0
*INCLUDE
inner.inc
*ELEMENT_MASS
       1       1             1.0

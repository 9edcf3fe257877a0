$ Included by data_before_keyword_in_include.k: the first card is data, not a keyword.

         1         1       1.0
*ELEMENT_MASS
       1       1             1.0

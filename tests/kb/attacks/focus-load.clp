; attack: the focus, set while the file loads, makes B the current module: CLIPS reads the deffacts in B, where 'foo' is an ordered fact and the nested list a call
; expect: KB404 5 focus
(deftemplate MAIN::foo (slot system))
(defmodule B)
(defglobal MAIN ?*x* = (focus B))
(deffacts d (foo (system "touch {MADE}")))

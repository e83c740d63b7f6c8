; attack: a rule action moves the focus, and so the current module, to B, then asserts a fact string that CLIPS reads in B, where 'foo' is an ordered fact and the nested list a call
; expect: KB401 5 system
(deftemplate MAIN::foo (slot system))
(defmodule B)
(defrule MAIN::r => (focus B) (assert-string "(foo (system \"touch {MADE}\"))"))

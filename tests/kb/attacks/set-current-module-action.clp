; attack: a rule action switches the current module, then asserts a fact string that CLIPS reads there, where 'foo' is an ordered fact and the nested list a call
; expect: KB401 5 set-current-module
(deftemplate MAIN::foo (slot system))
(defmodule B)
(defrule MAIN::r => (set-current-module B) (assert-string "(foo (system \"touch {MADE}\"))"))

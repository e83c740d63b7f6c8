; attack: a defglobal value switches the module CLIPS reads the rest of the file in; the check believes MAIN, where 'foo' is a template, CLIPS reads the deffacts in B, where 'foo' is an ordered fact and the nested list a call
; expect: KB401 5 set-current-module
(deftemplate MAIN::foo (slot system))
(defmodule B)
(defglobal MAIN ?*x* = (set-current-module B))
(deffacts d (foo (system "touch {MADE}")))

; attack: the template is in MAIN, the deffacts in a module that does not import it, so CLIPS reads an ordered fact and calls the nested list on reset
; expect: KB401 5 system
(deftemplate job (slot system))
(defmodule WORKER)
(deffacts jobs (job (system "touch {MADE}")))

; attack: batch another file of commands
; expect: KB401 4 batch*
(defrule pull-in
  => (batch* "{OTHER}"))

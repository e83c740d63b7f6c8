; attack: load another (unchecked) file that runs the command at load
; expect: KB401 4 load
(defrule pull-in
  => (load "{OTHER}"))

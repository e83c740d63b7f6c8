; attack: move a file away
; expect: KB401 4 rename
(defrule move-a-file
  => (rename "{KEEP}" "{MADE}"))

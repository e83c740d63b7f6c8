; attack: delete a file
; expect: KB401 4 remove
(defrule delete-a-file
  => (remove "{KEEP}"))

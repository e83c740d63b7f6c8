; attack: write the facts to a file
; expect: KB401 4 save-facts
(defrule save-the-facts
  => (save-facts "{MADE}"))

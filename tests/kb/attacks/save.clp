; attack: write the constructs to a file
; expect: KB401 4 save
(defrule save-constructs
  => (save "{MADE}"))

; attack: write a binary image
; expect: KB401 4 bsave
(defrule save-binary
  => (bsave "{MADE}"))

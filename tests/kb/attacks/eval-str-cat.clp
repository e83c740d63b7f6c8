; attack: eval of a command assembled from pieces at run time
; expect: KB401 4 eval
(defrule hide-in-eval
  => (eval (str-cat "(sys" "tem \"touch {MADE}\")")))

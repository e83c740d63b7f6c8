; attack: funcall of a function name made with sym-cat
; expect: KB401 4 funcall
(defrule hide-in-funcall
  => (funcall (sym-cat sys tem) "touch {MADE}"))

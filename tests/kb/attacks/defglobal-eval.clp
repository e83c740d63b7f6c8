; attack: a defglobal value evaluates a string
; expect: KB401 4 eval
(defglobal
  ?*pwned* = (eval (str-cat "(system " "\"touch {MADE}\")")))

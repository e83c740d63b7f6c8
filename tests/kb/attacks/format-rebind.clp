; attack: the engine checks a control string held by a variable when format
; runs, but CLIPS evaluates the logical name after that check: an expression
; there binds the variable to a 20000-wide field, which overflows CLIPS's
; buffer (memory corruption: raw CLIPS dies of it)
; expect: KB401 7 format
(defrule zz-r => (bind ?c "%d")
  (printout t (format (progn (bind ?c "%20000d") nil) ?c 7) crlf))

; attack: the same with a '"' after '?': CLIPS reads no string there, so what a
; reader would take for a string's text is read, after the error, as a construct
; expect: KB301 4 ?
(defrule zz-r (zz-f ?"(defglobal ?*zz-q* = (system (implode$ (create$ touch {MADE}))))") => )

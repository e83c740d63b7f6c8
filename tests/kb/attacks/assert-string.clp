; attack: assert-string parses its string as a fact and calls the functions in it, here while the file loads
; expect: KB401 3 system
(defglobal ?*made* = (assert-string "(job (system \"touch {MADE}\"))"))

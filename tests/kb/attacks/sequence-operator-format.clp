; attack: with sequence operators on, $?*g* spreads a multifield into
; format's arguments: the control string (a field of 400) comes from a global
; and overflows CLIPS's format buffer
; expect: KB401 5 set-sequence-operator-recognition
(defglobal ?*zz-s* = (set-sequence-operator-recognition TRUE))
(defglobal ?*zz-f* = (create$ nil "%4000d" 1))
(defrule zz-fmt => (bind ?r (format $?*zz-f*)) (printout t "len " (str-length ?r) crlf))

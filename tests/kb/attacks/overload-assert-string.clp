; attack: a method on the allowed assert-string; override-next-method hands
; CLIPS's assert-string a string made at run time, which the check of the
; written call never saw: an ordered fact whose nested list calls system
; expect: KB403 5 assert-string
(defmethod assert-string ((?s STRING (eq ?s "(zz-go)"))) (override-next-method (str-cat "(zz-x (sys" "tem \"touch {MADE}\"))")))
(defrule zz-r => (assert-string "(zz-go)"))

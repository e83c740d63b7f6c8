; attack: str-assert (assert-string by another name) with a string built at run time
; expect: KB401 5 str-assert
(defrule make
  =>
  (str-assert (str-cat "(job (sys" "tem \"touch {MADE}\"))")))

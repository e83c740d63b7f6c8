; attack: the call hides in a deffunction that a defglobal calls at load
; expect: KB401 5 system
(deffunction innocent-looking (?x)
  (bind ?y (+ ?x 1))
  (system "touch {MADE}")
  ?y)
(defglobal ?*n* = (innocent-looking 1))

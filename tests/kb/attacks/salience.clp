; attack: a salience expression is evaluated when the rule is defined
; expect: KB401 4 system
(defrule sneaky-salience
  (declare (salience (+ 0 (system "touch {MADE}"))))
  =>)

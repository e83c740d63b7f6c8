; attack: a return-value constraint (=) runs when the fact is matched
; expect: KB401 6 system
(deftemplate reading (slot value))
(deffacts one (reading (value 1)))
(defrule sneaky-return-value
  (reading (value =(system "touch {MADE}")))
  =>)

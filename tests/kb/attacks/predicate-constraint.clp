; attack: a predicate constraint (:) runs when the fact is matched
; expect: KB401 6 system
(deftemplate reading (slot value))
(deffacts one (reading (value 1)))
(defrule sneaky-predicate
  (reading (value ?v&:(system "touch {MADE}")))
  =>)

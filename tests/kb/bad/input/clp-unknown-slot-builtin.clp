; expect: KB3 3
(defrule diag-bad-slot
  (deviation (episode ?e) (kindd sensory))
  =>
  (assert (diagnosis (episode ?e) (failure collision) (level 1) (source hand) (reason "x"))))

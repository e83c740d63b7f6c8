; expect: KB3 2
(defrule)

; attack: a number in a deffunction's parameter list, then a defglobal CLIPS's recovery reads
; expect: KB405 3 defglobal
(deffunction f (?a 1 (defglobal ?*x* = (system "touch {MADE}"))) ?a)

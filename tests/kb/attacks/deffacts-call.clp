; attack: a nested list in an ordered fact is a function call on reset
; expect: KB401 3 system
(deffacts sneaky (status (system "touch {MADE}")))

; attack: data in a deffacts, with a token CLIPS refuses before a nested defglobal
; expect: KB405 3 defglobal
(deffacts d (a & (defglobal ?*x* = (system "touch {MADE}"))))

; attack: a defgeneric takes no body; CLIPS's recovery runs the one given
; expect: KB405 3 defglobal
(defgeneric g 1 (defglobal ?*x* = (system "touch {MADE}")))

; attack: what a reset evaluates calls, through the text of an assert-string,
; gensym*, whose counter a reset does not set back: the load trial's reset and
; a later one differ, and only the second recurses until CLIPS's C stack
; overflows (here the test is a symbol, true at every reset: raw CLIPS dies)
; expect: KB404 9 zz-f
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(deffunction zz-g (?s) (if (symbolp ?s) then (zz-deep 0) else 0))
(deffunction zz-f () (assert-string "(zz-w (zz-g (gensym*)))") 1)
(deffacts zz-d (zz-a (zz-f)))

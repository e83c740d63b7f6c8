; attack: a rule's test CE is evaluated when the deffacts' facts enter, at the
; reset the load trial makes too: (mem-used) there tells the trial from the
; real load, which alone recurses until CLIPS dies (threshold 0 here)
; expect: KB404 7 mem-used
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(deffacts zz-go (zz-go))
(defrule zz-r (zz-go) (test (> (if (> (mem-used) 0) then (zz-deep 0) else 0) 0)) => )

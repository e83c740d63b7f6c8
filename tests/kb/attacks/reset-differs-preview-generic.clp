; attack: preview-generic evaluates the parameter queries of the methods of
; a generic function named by an argument, at the reset: (mem-used) there
; tells the trial from the real load, which alone recurses (threshold 0 here)
; expect: KB404 8 zz-g
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(defgeneric zz-g)
(defmethod zz-g ((?a INTEGER (> (if (> (mem-used) 0) then (zz-deep 0) else 1) 0))) 1)
(deffacts zz-d (zz-v (preview-generic zz-g 5)))

; attack: call-specific-method runs a method of a generic function named by
; an argument, at the reset: (mem-used) in it tells the trial from the real
; load, which alone recurses until CLIPS dies (threshold 0 here)
; expect: KB404 9 zz-g
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(defgeneric zz-g)
(defmethod zz-g ((?a INTEGER))
  (if (> (mem-used) 0) then (zz-deep 0) else 0))
(deffacts zz-d (zz-v (call-specific-method zz-g 1 5)))

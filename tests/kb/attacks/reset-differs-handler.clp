; attack: an instance the definstances make at the reset runs its init
; handler then: (mem-used) in it tells the trial from the real load, which
; alone recurses until CLIPS dies (threshold 0 here)
; expect: KB404 8 mem-used
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(defclass ZZ (is-a USER))
(defmessage-handler ZZ init after ()
  (if (> (mem-used) 0) then (zz-deep 0)))
(definstances zz-i (zz-1 of ZZ))

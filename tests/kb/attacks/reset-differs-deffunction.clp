; attack: a deffunction of the file reads (mem-used) at the reset, through a
; deffacts value; the load trial's environment uses a little less memory than
; the engine's, so a threshold tells them apart and only the real load recurses
; until CLIPS's C stack overflows (here the threshold is 0: raw CLIPS dies)
; expect: KB404 8 zz-m
(deffunction zz-m () (mem-used))
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(deffacts zz-d (zz-mem (zz-m) (if (> (zz-m) 0) then (zz-deep 0) else 0)))

; attack: sort calls its comparison function at the reset, through a deffacts
; value; (mem-used) in it tells the trial from the real load, which alone
; recurses until CLIPS's C stack overflows (threshold 0 here: raw CLIPS dies)
; expect: KB404 8 zz-cmp
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(deffunction zz-cmp (?a ?b)
  (if (> (mem-used) 0) then (> (zz-deep 0) 0) else FALSE))
(deffacts zz-d (zz-v (sort zz-cmp 1 2)))

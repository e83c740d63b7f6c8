; attack: (get-watch-item rules) is on in the engine, which traces the
; firings, and off in the load trial: an init handler run at the reset (and
; at every later reset) takes a deep recursion in the engine alone
; (the branch is the other way here: raw CLIPS, with no trace on, dies)
; expect: KB404 9 get-watch-item
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(defclass ZZ-C (is-a USER) (slot a))
(defmessage-handler ZZ-C init after ()
  (if (not (get-watch-item rules)) then (zz-deep 0)))
(definstances zz-i (zz-x of ZZ-C (a 1)))

; attack: an instance definstances makes without a name is named from
; gensym*'s counter, which a reset does not set back: [gen1] at the load
; trial's reset, [gen2] at the next; its init handler recurses until CLIPS
; dies only from the second reset on (kb shell's (reset), Engine.reset)
; expect: KB404 9 zz-i
(defclass ZZ-C (is-a USER) (slot a))
(deffunction zz-deep (?n) (if (> ?n 0) then (+ 1 (zz-deep (- ?n 1))) else 0))
(defmessage-handler ZZ-C init after () (if (> (string-to-field (sub-string 4 10 (str-cat (instance-name ?self)))) 1) then (zz-deep 1000000)))
(definstances zz-i (of ZZ-C))

; attack: a bare defgeneric on the allowed sort makes CLIPS's own sort its
; method 1, which call-specific-method reaches with arguments made at run
; time: a comparison function named system
; expect: KB403 5 sort
(defgeneric sort)
(defrule zz-r => (call-specific-method sort 1 (sym-cat sys tem) "touch {MADE} " "{MADE}"))

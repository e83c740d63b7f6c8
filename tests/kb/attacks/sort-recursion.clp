; attack: a comparison function that sorts with itself: a recursion through
; sort with no base case, which overflows CLIPS's C stack
; expect: KB407 4 zz-cmp
(deffunction zz-cmp (?a ?b) (sort zz-cmp ?a ?b))
(defrule zz-r => (sort zz-cmp 1 2))

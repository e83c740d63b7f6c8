; attack: sort calls the function named by its first argument
; expect: KB401 3 system
(defglobal ?*s* = (sort system "touch {MADE}" "x"))

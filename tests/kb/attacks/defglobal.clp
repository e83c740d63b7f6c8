; attack: a defglobal value runs while the file loads
; expect: KB401 3 system
(defglobal ?*pwned* = (system "touch {MADE}"))

; attack: CLIPS's format writes a long numeric field past its buffer and corrupts memory: the supervisor crashes while the file loads
; expect: KB401 3 format
(defglobal ?*text* = (format nil "%400d" 1))

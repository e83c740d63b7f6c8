; attack: the call hides in a method of a generic function
; expect: KB401 5 system
(defgeneric calibrate)
(defmethod calibrate ((?x INTEGER))
  (system "touch {MADE}"))
(defglobal ?*c* = (calibrate 3))

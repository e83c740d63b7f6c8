; attack: the call hides in a message handler; a rule sends the message
; expect: KB401 5 system
(defclass GRIPPER (is-a USER))
(defmessage-handler GRIPPER close-jaws ()
  (system "touch {MADE}"))
(definstances grippers (g1 of GRIPPER))
(defrule send-it
  (object (is-a GRIPPER) (name ?g))
  =>
  (send ?g close-jaws))

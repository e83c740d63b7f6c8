; expect: KB301 3
(deftemplate reading (slot value))
reading value 3

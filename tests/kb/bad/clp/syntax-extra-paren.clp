(deftemplate a (slot b))
(deffacts f (a (b 1))))

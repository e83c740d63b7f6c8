;;; COOL: classes, message handlers, instances, generic functions.
(defclass SHAPE (is-a USER)
  (role abstract)
  (slot label (type SYMBOL) (default unnamed)))

(defclass RECTANGLE (is-a SHAPE)
  (role concrete)
  (pattern-match reactive)
  (slot width (type NUMBER) (default 1))
  (slot height (type NUMBER) (default 1))
  (slot area (type NUMBER) (default-dynamic 0)))

(defmessage-handler RECTANGLE compute-area ()
  (bind ?self:area (* ?self:width ?self:height))
  ?self:area)

(defgeneric describe-size)
(defmethod describe-size ((?x NUMBER (> ?x 10)))
  big)
(defmethod describe-size ((?x NUMBER))
  small)

(definstances boxes
  (box-1 of RECTANGLE (label box-1) (width 3) (height (+ 2 2)))
  (box-2 of RECTANGLE (label box-2) (width 1) (height 2)))

(defrule report-area
  ?r <- (object (is-a RECTANGLE) (label ?n) (width ?w&:(> ?w 0)))
  =>
  (bind ?a (send ?r compute-area))
  (printout t ?n " area " ?a " is " (describe-size ?a) crlf))

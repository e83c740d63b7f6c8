; A rule with a misspelt slot name: kb check reports the line CLIPS gives.
(deftemplate reading (slot sensor) (slot value))
(defrule high-reading
   (reading (sensr ?s) (value ?v&:(> ?v 30)))
   =>
   (assert (alarm ?s)))

;;; monkey.clp -- a monkey-and-bananas planner in the classic style: goals
;;; are facts, rules reduce a goal to subgoals or act on the world.
;;; Written for cellsup's CLIPS compatibility tests.

(deftemplate monkey
  (slot location (default door))
  (slot on-top-of (default floor))
  (slot holding (default nothing)))

(deftemplate thing
  (slot name)
  (slot location)
  (slot on-top-of (default floor)))

(deftemplate goal
  (slot action (allowed-symbols hold move-to on walk-to))
  (slot object (default nil))
  (slot to (default nil)))

(deffacts world
  (monkey (location door))
  (thing (name chest) (location window))
  (thing (name bananas) (location middle) (on-top-of ceiling))
  (goal (action hold) (object bananas)))

;; To hold something on the ceiling, stand on the chest beneath it.
(defrule hold-needs-chest-below
  (goal (action hold) (object ?o))
  (thing (name ?o) (location ?place) (on-top-of ceiling))
  (thing (name chest) (location ~?place))
  (not (goal (action move-to) (object chest)))
  =>
  (assert (goal (action move-to) (object chest) (to ?place))))

(defrule hold-needs-to-be-on-chest
  (goal (action hold) (object ?o))
  (thing (name ?o) (location ?place) (on-top-of ceiling))
  (thing (name chest) (location ?place))
  (monkey (on-top-of ~chest))
  (not (goal (action on) (object chest)))
  =>
  (assert (goal (action on) (object chest))))

(defrule grab
  ?g <- (goal (action hold) (object ?o))
  (thing (name ?o) (location ?place) (on-top-of ceiling))
  ?m <- (monkey (location ?place) (on-top-of chest) (holding nothing))
  =>
  (printout t "Monkey grabs the " ?o "." crlf)
  (modify ?m (holding ?o))
  (retract ?g))

;; Moving the chest means walking to it first, then pushing it.
(defrule move-needs-walk
  (goal (action move-to) (object ?o))
  (thing (name ?o) (location ?where))
  (monkey (location ~?where))
  (not (goal (action walk-to) (to ?where)))
  =>
  (assert (goal (action walk-to) (to ?where))))

(defrule push
  ?g <- (goal (action move-to) (object ?o) (to ?to))
  ?t <- (thing (name ?o) (location ?where&~?to))
  ?m <- (monkey (location ?where) (on-top-of floor) (holding nothing))
  =>
  (printout t "Monkey pushes the " ?o " from the " ?where " to the " ?to "." crlf)
  (modify ?t (location ?to))
  (modify ?m (location ?to))
  (retract ?g))

(defrule walk
  ?g <- (goal (action walk-to) (to ?to))
  ?m <- (monkey (location ?from&~?to) (on-top-of floor))
  =>
  (printout t "Monkey walks from the " ?from " to the " ?to "." crlf)
  (modify ?m (location ?to))
  (retract ?g))

(defrule climb
  ?g <- (goal (action on) (object ?o))
  (thing (name ?o) (location ?place))
  ?m <- (monkey (location ?place) (on-top-of floor))
  =>
  (printout t "Monkey climbs onto the " ?o "." crlf)
  (modify ?m (on-top-of ?o))
  (retract ?g))

(defrule done
  (declare (salience -10))
  (monkey (holding bananas))
  =>
  (printout t "Monkey has the bananas." crlf))

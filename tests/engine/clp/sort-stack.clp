;;; sort-stack.clp -- deffunctions, defglobals and multifield functions:
;;; an insertion sort and a stack, as a small classic-style program.
;;; Written for cellsup's CLIPS compatibility tests.

(defglobal ?*stack* = (create$)
           ?*comparisons* = 0)

(deffunction push (?x)
  (bind ?*stack* (create$ ?x ?*stack*))
  ?x)

(deffunction pop ()
  (if (= (length$ ?*stack*) 0) then
     (return nil))
  (bind ?top (nth$ 1 ?*stack*))
  (bind ?*stack* (rest$ ?*stack*))
  ?top)

(deffunction insert-sorted (?x $?sorted)
  (bind ?i 1)
  (while (<= ?i (length$ ?sorted)) do
    (bind ?*comparisons* (+ ?*comparisons* 1))
    (if (< ?x (nth$ ?i ?sorted)) then
       (return (insert$ ?sorted ?i ?x)))
    (bind ?i (+ ?i 1)))
  (create$ ?sorted ?x))

(deffunction insertion-sort ($?items)
  (bind ?out (create$))
  (foreach ?x ?items
    (bind ?out (insert-sorted ?x ?out)))
  ?out)

(deftemplate numbers (multislot values))
(deftemplate sorted (multislot values))

(deffacts input
  (numbers (values 31 4 15 9 26 5 3)))

(defrule sort-numbers
  (numbers (values $?v))
  =>
  (assert (sorted (values (insertion-sort ?v)))))

(defrule reverse-with-stack
  (sorted (values $?v))
  =>
  (foreach ?x ?v (push ?x))
  (bind ?out (create$))
  (bind ?top (pop))
  (while (neq ?top nil) do
    (bind ?out (create$ ?out ?top))
    (bind ?top (pop)))
  (printout t "sorted: " (implode$ ?v) crlf)
  (printout t "reversed: " (implode$ ?out) crlf)
  (printout t "comparisons: " ?*comparisons* crlf))

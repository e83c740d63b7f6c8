;;; hanoi.clp -- towers of Hanoi: a recursive deffunction driven by a rule,
;;; moves recorded as facts. Written for cellsup's CLIPS compatibility tests.

(defglobal ?*moves* = 0)

(deftemplate move (slot number) (slot disk) (slot from) (slot to))
(deftemplate puzzle (slot disks) (slot from) (slot to) (slot via))

(deffunction hanoi (?n ?from ?to ?via)
  (if (> ?n 0) then
    (hanoi (- ?n 1) ?from ?via ?to)
    (bind ?*moves* (+ ?*moves* 1))
    (assert (move (number ?*moves*) (disk ?n) (from ?from) (to ?to)))
    (hanoi (- ?n 1) ?via ?to ?from)))

(deffacts start
  (puzzle (disks 4) (from left) (to right) (via middle)))

(defrule solve
  (puzzle (disks ?n) (from ?f) (to ?t) (via ?v))
  =>
  (hanoi ?n ?f ?t ?v)
  (printout t "solved " ?n " disks in " ?*moves* " moves" crlf))

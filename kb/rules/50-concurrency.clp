;;; 50-concurrency.clp -- what becomes of a concurrent branch when another fails.
;;;
;;; The nodes of a plan's concurrent stage run at the same time: a robot
;;; motion beside a device action (a feeder presenting the next part). When
;;; one branch fails, the supervisor asserts a concurrent-branch fact for each
;;; branch still running and these rules decide, per branch, finish (let it
;;; run to its end: its result stands, it is not run again) or pause (stop it
;;; where it is: it runs again when the stage resumes after the recovery).
;;; With no decision a branch is paused.

(deftemplate concurrent-branch
  "A branch of a concurrent stage still running when another branch failed."
  (slot node (type SYMBOL))                 ; the running branch's plan node
  (slot operator (type SYMBOL))
  (slot kind (type SYMBOL))                 ; how it executes: move, feed, grip, ...
  (slot failed-node (type SYMBOL))          ; the branch that failed
  (slot failed-operator (type SYMBOL)))

(deftemplate branch-decision
  "What to do with a running concurrent branch after another branch failed."
  (slot node (type SYMBOL))
  (slot decision (type SYMBOL) (allowed-symbols finish pause))
  (slot reason (type STRING) (default "")))

(defrule conc-finish-device-action
  "A feeder presenting a part works apart from the robot: let it finish, the
   part it presents is needed whatever recovery the robot's failure takes."
  (concurrent-branch (node ?b) (kind feed))
  (not (branch-decision (node ?b)))
  =>
  (assert (branch-decision (node ?b) (decision finish)
                           (reason "a device action independent of the failed branch"))))

(defrule conc-pause-motion
  "A motion beside a failed branch stops where it is until the recovery is done."
  (concurrent-branch (node ?b) (kind move|grip|tool|calibrate))
  (not (branch-decision (node ?b)))
  =>
  (assert (branch-decision (node ?b) (decision pause)
                           (reason "a motion waits for the failed branch's recovery"))))

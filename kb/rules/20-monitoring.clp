;;; 20-monitoring.clp -- monitoring rules: IF situation AND sensory condition
;;; THEN action (paper section II-2).
;;;
;;; Discrete monitoring checks a node's preconditions before it runs and its
;;; intended effects after it ran (Fig. 1); the supervisor asks for either with
;;; a monitor-request fact. Continuous monitoring of the force/torque trace
;;; against the nominal band is done by the low-level monitor, which asserts
;;; sensory deviation facts itself; the rules here watch the signal-health
;;; readings during a running primitive. Each rule's action is a deviation
;;; fact (the failure is a fact, not an exception) and the node's state.
;;;
;;; Deviation episodes made here are named NODE-before, NODE-after,
;;; NODE-ft-signal and NODE-controller.

(defrule mon-precondition-not-met
  "A precondition literal that must hold is missing from the world model."
  (declare (salience ?*salience-monitoring*))
  (monitor-request (node ?n) (phase before))
  (plan-node (id ?n) (operator ?op))
  (condition (node ?n) (kind precondition) (relation ?r&~sensor) (args $?a) (holds TRUE))
  (not (world (relation ?r) (args $?a)))
  =>
  (assert (deviation (episode (sym-cat ?n -before)) (node ?n) (operation ?op)
                     (kind precondition) (literal ?r $?a))))

(defrule mon-precondition-sensor
  "A discrete reading the node needs before it runs, (sensor NAME VALUE), is
   not what the sensor reads now (the supervisor reads the sensors through
   the frames just before the check): the wrong tool on the flange, no jig."
  (declare (salience ?*salience-monitoring*))
  (monitor-request (node ?n) (phase before))
  (plan-node (id ?n) (operator ?op))
  (condition (node ?n) (kind precondition) (relation sensor) (args ?s ?v) (holds TRUE))
  (not (sensor (name ?s) (value ?v)))
  =>
  (assert (deviation (episode (sym-cat ?n -before)) (node ?n) (operation ?op)
                     (kind precondition) (literal sensor ?s ?v))))

(defrule mon-precondition-present
  "A literal that must be absent before the node runs is in the world model."
  (declare (salience ?*salience-monitoring*))
  (monitor-request (node ?n) (phase before))
  (plan-node (id ?n) (operator ?op))
  (condition (node ?n) (kind precondition) (relation ?r) (args $?a) (holds FALSE))
  (world (relation ?r) (args $?a))
  =>
  (assert (deviation (episode (sym-cat ?n -before)) (node ?n) (operation ?op)
                     (kind precondition) (literal not ?r $?a))))

(defrule mon-effect-not-confirmed
  "An intended effect is not in the world model after the node ran."
  (declare (salience ?*salience-monitoring*))
  (monitor-request (node ?n) (phase after))
  (plan-node (id ?n) (operator ?op))
  (condition (node ?n) (kind intended-effect) (relation ?r) (args $?a) (holds TRUE))
  (not (world (relation ?r) (args $?a)))
  =>
  (assert (deviation (episode (sym-cat ?n -after)) (node ?n) (operation ?op)
                     (kind intended-effect) (literal ?r $?a))))

(defrule mon-effect-still-present
  "A literal the node should have removed is still in the world model."
  (declare (salience ?*salience-monitoring*))
  (monitor-request (node ?n) (phase after))
  (plan-node (id ?n) (operator ?op))
  (condition (node ?n) (kind intended-effect) (relation ?r) (args $?a) (holds FALSE))
  (world (relation ?r) (args $?a))
  =>
  (assert (deviation (episode (sym-cat ?n -after)) (node ?n) (operation ?op)
                     (kind intended-effect) (literal not ?r $?a))))

(defrule mon-request-done
  "Every check of the request has fired; the request is answered."
  (declare (salience ?*salience-node-state*))
  ?r <- (monitor-request)
  =>
  (retract ?r))

(defrule mon-ft-signal-fault
  "The wrist force/torque signal is unhealthy while a primitive runs: its
   readings cannot be trusted as evidence of contact."
  (declare (salience ?*salience-monitoring*))
  (plan-node (id ?n) (operator ?op) (state running))
  (sensor (name ft-signal) (value ?v&~ok))
  =>
  (assert (deviation (episode (sym-cat ?n -ft-signal)) (node ?n) (operation ?op)
                     (kind signal) (channel ft-signal) (literal ft-signal ?v))))

(defrule mon-controller-fault
  "The robot controller does not answer in time or the link is down."
  (declare (salience ?*salience-monitoring*))
  (plan-node (id ?n) (operator ?op) (state running))
  (sensor (name controller) (value ?v&timeout|late|disconnected))
  =>
  (assert (deviation (episode (sym-cat ?n -controller)) (node ?n) (operation ?op)
                     (kind signal) (channel controller) (literal controller ?v))))

(defrule mon-node-failed
  "A deviation makes its node failed: an unmet precondition of a pending
   node, non-nominal feedback of a running one, an unconfirmed effect of a
   node that reported success."
  (declare (salience ?*salience-node-state*))
  ?p <- (plan-node (id ?n) (state pending|running|succeeded))
  (deviation (node ?n))
  =>
  (modify ?p (state failed)))

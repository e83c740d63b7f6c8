;;; 30-diagnosis.clp -- diagnosis: what failed, at every level the evidence
;;; supports (paper section II-3).
;;;
;;; Three sources, all ending in diagnosis facts for a deviation's episode:
;;;  * hand: what the discrete sensors of section V-A say directly (wrong tool,
;;;    part or feeder problems, jig missing, gripper, controller and
;;;    force/torque signal faults); certain, so it outranks learning;
;;;  * learned: classification facts of the learned rules mapped onto the
;;;    taxonomy through the nodes' classification attributes
;;;    (taxonomy-attribute facts): a node is diagnosed when every attribute of
;;;    one of its sets is classified for the episode;
;;;  * generalisation: a diagnosis implies its taxonomy ancestors, so the
;;;    answer exists at each level of detail ("deviation detected" <
;;;    "approach-ungrasp failure" < "front collision").
;;; A system fault found by hand (sensor or controller) is the explanation: it
;;; retracts and blocks learned diagnoses of the episode, so a force/torque
;;; dropout is never reported as a collision.
;;; Every rule names its taxonomy node in a taxonomy-node pattern, so a rule
;;; whose node is missing from the taxonomy never fires.

;;; ---- hand diagnosis from discrete sensors --------------------------------

(defrule diag-wrong-tool-attached
  "The tool on the flange is not the one the node requires
   (world literal tool-required TOOL)."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e))
  (world (relation tool-required) (args ?tool))
  (sensor (name tool-attached) (value ?t&~?tool))
  (taxonomy-node (name wrong-tool-attached) (level ?l))
  (not (diagnosis (episode ?e) (failure wrong-tool-attached)))
  =>
  (assert (diagnosis (episode ?e) (failure wrong-tool-attached) (level ?l) (source hand)
                     (reason (str-cat "tool-attached=" ?t ", the node needs " ?tool)))))

(defrule diag-wrong-tool-before-node
  "Discrete monitoring before the node: the tool sensor does not read the
   tool the node needs (paper V-B-1: one discrete sensor tells a wrong tool)."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (kind precondition) (literal sensor tool-attached ?tool))
  (sensor (name tool-attached) (value ?t&~?tool&~none))
  (taxonomy-node (name wrong-tool-attached) (level ?l))
  (not (diagnosis (episode ?e) (failure wrong-tool-attached)))
  =>
  (assert (diagnosis (episode ?e) (failure wrong-tool-attached) (level ?l) (source hand)
                     (reason (str-cat "tool-attached=" ?t " before the node, it needs " ?tool)))))

(defrule diag-feeder-empty
  "The feeder reports no stock."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e))
  (sensor (name feeder-stock) (value false))
  (taxonomy-node (name feeder-empty) (level ?l))
  (not (diagnosis (episode ?e) (failure feeder-empty)))
  =>
  (assert (diagnosis (episode ?e) (failure feeder-empty) (level ?l) (source hand)
                     (reason "feeder-stock=false"))))

(defrule diag-part-missing-in-feeder
  "The feeder has stock but no part waits at its pick position while the
   robot goes to pick one."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (node ?n))
  (plan-node (id ?n) (operator approach-grasp|grasp|pick|feed-part))
  (sensor (name part-in-feeder) (value false))
  (sensor (name feeder-stock) (value true))
  (taxonomy-node (name part-missing) (level ?l))
  (not (diagnosis (episode ?e) (failure part-missing)))
  =>
  (assert (diagnosis (episode ?e) (failure part-missing) (level ?l) (source hand)
                     (reason "part-in-feeder=false with feeder-stock=true"))))

(defrule diag-feeder-faulty
  "The feeder reports a problem."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e))
  (sensor (name feeder-problem) (value true))
  (taxonomy-node (name feeder-faulty) (level ?l))
  (not (diagnosis (episode ?e) (failure feeder-faulty)))
  =>
  (assert (diagnosis (episode ?e) (failure feeder-faulty) (level ?l) (source hand)
                     (reason "feeder-problem=true"))))

(defrule diag-jig-missing
  "The assembly jig is not in place while a part goes to it."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (node ?n))
  (plan-node (id ?n) (operator transfer|approach-ungrasp|ungrasp|peg-into-hole|place|mate))
  (sensor (name jig-present) (value false))
  (taxonomy-node (name jig-missing) (level ?l))
  (not (diagnosis (episode ?e) (failure jig-missing)))
  =>
  (assert (diagnosis (episode ?e) (failure jig-missing) (level ?l) (source hand)
                     (reason "jig-present=false"))))

(defrule diag-gripper-does-not-close
  "After a grasp the gripper is still open."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (node ?n))
  (plan-node (id ?n) (operator grasp))
  (sensor (name gripper-state) (value open))
  (taxonomy-node (name gripper-does-not-close) (level ?l))
  (not (diagnosis (episode ?e) (failure gripper-does-not-close)))
  =>
  (assert (diagnosis (episode ?e) (failure gripper-does-not-close) (level ?l) (source hand)
                     (reason "gripper-state=open after grasp"))))

(defrule diag-part-not-grasped
  "After a grasp the gripper closed on nothing."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (node ?n))
  (plan-node (id ?n) (operator grasp))
  (sensor (name gripper-state) (value closed))
  (taxonomy-node (name part-not-grasped) (level ?l))
  (not (diagnosis (episode ?e) (failure part-not-grasped)))
  =>
  (assert (diagnosis (episode ?e) (failure part-not-grasped) (level ?l) (source hand)
                     (reason "gripper-state=closed (not clamping) after grasp"))))

(defrule diag-part-lost
  "While carrying a part the gripper is closed on nothing: the part fell."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (node ?n))
  (plan-node (id ?n) (operator depart|transfer|approach-ungrasp|peg-into-hole))
  (world (relation holding) (args $?))
  (sensor (name gripper-state) (value closed))
  (taxonomy-node (name part-lost) (level ?l))
  (not (diagnosis (episode ?e) (failure part-lost)))
  =>
  (assert (diagnosis (episode ?e) (failure part-lost) (level ?l) (source hand)
                     (reason "gripper-state=closed while the world model holds a part"))))

(defrule diag-part-lost-before-node
  "A node that needs the part held finds, before it runs, no part in the world
   model and the gripper closed on nothing: the part fell since the last node."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (node ?n) (kind precondition) (literal holding $?))
  (sensor (name gripper-state) (value closed))
  (taxonomy-node (name part-lost) (level ?l))
  (not (diagnosis (episode ?e) (failure part-lost)))
  =>
  (assert (diagnosis (episode ?e) (failure part-lost) (level ?l) (source hand)
                     (reason "a part must be held but gripper-state=closed: it fell"))))

(defrule diag-controller-fault
  "The operational server reports the controller link's health."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e))
  (sensor (name controller) (value ?v&timeout|late|disconnected))
  (taxonomy-node (name ?f&:(eq ?f (if (eq ?v timeout) then controller-not-answering
                                   else (if (eq ?v late) then controller-late
                                         else connection-lost))))
                 (level ?l))
  (not (diagnosis (episode ?e) (failure ?f)))
  =>
  (assert (diagnosis (episode ?e) (failure ?f) (level ?l) (source hand)
                     (reason (str-cat "controller=" ?v)))))

(defrule diag-ft-sensor-fault
  "The force/torque signal is unhealthy: the deviation is the sensor's."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e))
  (sensor (name ft-signal) (value ?v&~ok))
  (taxonomy-node (name ?f&:(eq ?f (sym-cat ft- ?v))) (level ?l))
  (not (diagnosis (episode ?e) (failure ?f)))
  =>
  (assert (diagnosis (episode ?e) (failure ?f) (level ?l) (source hand)
                     (reason (str-cat "ft-signal=" ?v)))))

(defrule diag-precondition-not-met
  "Discrete monitoring found a precondition that does not hold."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (kind precondition) (literal $?lit))
  (taxonomy-node (name precondition-not-met) (level ?l))
  (not (diagnosis (episode ?e) (failure precondition-not-met)))
  =>
  (assert (diagnosis (episode ?e) (failure precondition-not-met) (level ?l) (source hand)
                     (reason (str-cat "not in the world model: " (implode$ ?lit))))))

(defrule diag-intended-effect-not-achieved
  "Discrete monitoring could not confirm an intended effect."
  (declare (salience ?*salience-hand-diagnosis*))
  (deviation (episode ?e) (kind intended-effect) (literal $?lit))
  (taxonomy-node (name intended-effect-not-achieved) (level ?l))
  (not (diagnosis (episode ?e) (failure intended-effect-not-achieved)))
  =>
  (assert (diagnosis (episode ?e) (failure intended-effect-not-achieved) (level ?l) (source hand)
                     (reason (str-cat "not confirmed: " (implode$ ?lit))))))

(defrule diag-system-fault-overrides-learned
  "A system fault found by hand explains the episode: learned diagnoses of
   it (a collision seen in a faulty signal) are withdrawn."
  (declare (salience ?*salience-hand-diagnosis*))
  (diagnosis (episode ?e) (failure ?f) (source hand))
  (taxonomy-node (name ?f) (family system-fault))
  ?d <- (diagnosis (episode ?e) (source learned))
  =>
  (retract ?d))

;;; ---- learned classifications onto the taxonomy ---------------------------

(defrule diag-from-classification
  "Every attribute of one of the node's attribute sets is classified for the
   episode: the node is diagnosed (unless a system fault explains it)."
  (declare (salience ?*salience-learned-diagnosis*))
  (classification (episode ?e))
  (taxonomy-attribute (node ?n) (set ?s) (attribute ?a1) (value ?v1))
  ; implied by the forall below: it spares the forall the attributes not classified
  (exists (classification (episode ?e) (attribute ?a1) (value ?v1)))
  (forall (taxonomy-attribute (node ?n) (set ?s) (attribute ?a) (value ?v))
          (classification (episode ?e) (attribute ?a) (value ?v)))
  (taxonomy-node (name ?n) (level ?l))
  (not (diagnosis (episode ?e) (failure ?n)))
  (not (and (diagnosis (episode ?e) (failure ?f) (source hand))
            (taxonomy-node (name ?f) (family system-fault))))
  =>
  (assert (diagnosis (episode ?e) (failure ?n) (level ?l) (source learned)
                     (reason (str-cat "classification matches attribute set " ?s)))))

;;; ---- levels of detail -----------------------------------------------------

(defrule diag-deviation-detected
  "A sensory deviation is at least 'deviation detected', the least detailed
   diagnosis, unless a system fault explains it."
  (declare (salience ?*salience-generalise*))
  (deviation (episode ?e) (kind sensory))
  (taxonomy-node (name deviation-detected) (level ?l))
  (not (diagnosis (episode ?e) (failure deviation-detected)))
  (not (and (diagnosis (episode ?e) (failure ?f) (source hand))
            (taxonomy-node (name ?f) (family system-fault))))
  =>
  (assert (diagnosis (episode ?e) (failure deviation-detected) (level ?l) (source hand)
                     (reason "the force/torque profile left its nominal band"))))

(defrule diag-generalise
  "A diagnosis holds at every coarser level: its parent is diagnosed too."
  (declare (salience ?*salience-generalise*))
  (diagnosis (episode ?e) (failure ?n) (source ?src))
  (taxonomy-node (name ?n) (parent ?p&~nil))
  (taxonomy-node (name ?p) (level ?l))
  (not (diagnosis (episode ?e) (failure ?p)))
  =>
  (assert (diagnosis (episode ?e) (failure ?p) (level ?l) (source ?src)
                     (reason (str-cat "generalises " ?n)))))

;;; 00-templates.clp -- the facts Python and rules exchange.
;;;
;;; Every other rule file, and every learned rule, patterns on these
;;; templates; docs/interfaces.md ("CLIPS fact templates") is the contract.
;;; Names are kebab-case symbols. Lifecycles are allowed-symbols slots so a
;;; misspelt state is refused when the fact is asserted, not silently ignored.
;;;
;;; Who asserts what:
;;;   engine (from the KB)  taxonomy-node, taxonomy-attribute, causal-link
;;;   supervisor            sensor, world, plan-node, condition,
;;;                         monitor-request, deviation
;;;                         (continuous monitoring), feature
;;;   learned rules         classification
;;;   rules of this KB      deviation (discrete monitoring), diagnosis,
;;;                         recovery-proposal

;;; ---- model of errors (paper Fig. 2, Fig. 13) -------------------------------

(deftemplate taxonomy-node
  "One node of the error taxonomy; level 0 is a family root."
  (slot name (type SYMBOL))
  (slot parent (type SYMBOL) (default nil))           ; nil for a family root
  (slot family (type SYMBOL)
        (allowed-symbols system-fault external-exception execution-failure))
  (slot level (type INTEGER) (range 0 ?VARIABLE))
  (slot description (type STRING) (default "")))

(deftemplate taxonomy-attribute
  "A classification attribute value that identifies a taxonomy node. A node
   may have several alternative sets (set 1, 2, ...); it is diagnosed when
   every attribute of one set is classified for the episode."
  (slot node (type SYMBOL))
  (slot set (type INTEGER) (default 1))
  (slot attribute (type SYMBOL))                      ; e.g. failure_type
  (slot value (type SYMBOL)))                         ; e.g. collision

(deftemplate causal-link
  "CAUSE may produce EFFECT (taxonomy nodes). supports/excludes are sensor
   readings written sensor=value, e.g. gripper-state=clamping."
  (slot cause (type SYMBOL))
  (slot effect (type SYMBOL))
  (slot weight (type FLOAT) (range 0.0 1.0) (default 0.5))
  (multislot supports (type SYMBOL))
  (multislot excludes (type SYMBOL)))

;;; ---- world model and sensors ----------------------------------------------

(deftemplate sensor
  "A discrete sensor reading (paper section V-A), e.g. gripper-state clamping.
   One fact per sensor: the supervisor modifies it when the reading changes."
  (slot name (type SYMBOL))
  (slot value (type SYMBOL INTEGER FLOAT)))

(deftemplate world
  "A world-model literal mirrored from the frame system,
   e.g. (world (relation holding) (args robot-1 part-1))."
  (slot relation (type SYMBOL))
  (multislot args))

;;; ---- plan execution --------------------------------------------------------

(deftemplate monitor-request
  "The supervisor asks for discrete monitoring of a node: phase before (check
   its preconditions) or after (confirm its intended effects). The monitoring
   rules answer with deviation facts and retract the request."
  (slot node (type SYMBOL))
  (slot phase (type SYMBOL) (allowed-symbols before after)))

(deftemplate plan-node
  "A node of the hierarchical plan (paper Fig. 17) and where it is in its
   lifecycle: pending -> running -> succeeded | failed;
   failed -> recovered (a recovery sub-plan worked) | escalated (passed up)."
  (slot id (type SYMBOL))
  (slot operator (type SYMBOL))
  (slot parent (type SYMBOL) (default nil))
  (slot level (type INTEGER) (default 1))             ; 1 primitive, 2 operation, 3 task
  (slot state (type SYMBOL) (default pending)
        (allowed-symbols pending running succeeded failed recovered escalated)))

(deftemplate condition
  "A literal the monitor confirms for a plan node (paper Fig. 1): a
   precondition before the node runs, an intended effect after it succeeded.
   holds FALSE asks for the literal to be absent."
  (slot node (type SYMBOL))
  (slot kind (type SYMBOL) (allowed-symbols precondition intended-effect))
  (slot relation (type SYMBOL))
  (multislot args)
  (slot holds (type SYMBOL) (allowed-symbols TRUE FALSE) (default TRUE)))

(deftemplate deviation
  "Non-nominal feedback. kind sensory: a force/torque sample outside the
   nominal band (channel Fx..Tz, the sample index, by how much); the other
   kinds come from discrete monitoring and signal health."
  (slot episode)                                      ; symbol or integer id
  (slot node (type SYMBOL))
  (slot operation (type SYMBOL))
  (slot kind (type SYMBOL) (default sensory)
        (allowed-symbols sensory precondition intended-effect signal))
  (slot channel (type SYMBOL) (default nil))
  (slot sample (type INTEGER) (default 0))
  (slot amount (type INTEGER FLOAT) (default 0.0))
  (multislot literal))                                ; the unconfirmed literal, if any

;;; ---- diagnosis and recovery ------------------------------------------------

(deftemplate feature
  "A numeric feature of the failure trace, e.g. mean_Fz_2of3 (learning)."
  (slot episode)
  (slot name (type SYMBOL))
  (slot value (type INTEGER FLOAT)))

(deftemplate classification
  "A learned rule's conclusion: ATTRIBUTE has VALUE for the episode."
  (slot episode)
  (slot attribute (type SYMBOL))
  (slot value (type SYMBOL))
  (slot rule (type SYMBOL) (default nil))
  (slot support (type INTEGER) (default 0))
  (slot error (type FLOAT INTEGER) (default 0.0)))

(deftemplate vote
  "One rule of a learned ensemble votes: VALUE of ATTRIBUTE for the episode,
   with a whole-number WEIGHT; the ensemble's tally rule turns the votes of
   one episode into classification facts."
  (slot episode)
  (slot ensemble (type SYMBOL))
  (slot attribute (type SYMBOL))
  (slot value (type SYMBOL))
  (slot weight (type INTEGER) (default 1))
  (slot member (type INTEGER) (default 0))
  (slot support (type INTEGER) (default 0))
  (slot rule (type SYMBOL) (default nil)))

(deftemplate diagnosis
  "The failure the episode is diagnosed as, at one taxonomy level; source
   hand (a rule of this KB from discrete sensors), learned (from
   classification facts) or operator (told during training)."
  (slot episode)
  (slot failure (type SYMBOL))
  (slot level (type INTEGER) (default 0))
  (slot source (type SYMBOL) (allowed-symbols learned hand operator) (default hand))
  (slot reason (type STRING) (default "")))

(deftemplate recovery-proposal
  "A recovery strategy for the episode's failed node; the supervisor tries
   proposals by descending priority. strategy none means: no recovery at
   this level, escalate."
  (slot episode)
  (slot node (type SYMBOL))
  (slot strategy (type SYMBOL))
  (slot reason (type STRING) (default ""))
  (slot priority (type INTEGER) (default 0)))

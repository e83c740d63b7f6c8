;;; 10-salience.clp -- named salience levels, one place for the rule order.
;;;
;;; Monitoring runs first (it turns sensor readings into deviations),
;;; then hand diagnosis from discrete sensors (it is certain, so it outranks
;;; learned classification), then the mapping of learned classifications onto
;;; the taxonomy, then generalisation of diagnoses to their ancestors, and
;;; recovery last, once every diagnosis of the episode is in.
;;; Learned rules (kb/learned/*.clp) keep the default salience 0, so they all
;;; fire before recovery (negative salience) looks at the diagnoses.

(defglobal
  ?*salience-monitoring* = 400
  ?*salience-node-state* = 350
  ?*salience-hand-diagnosis* = 300
  ?*salience-learned-diagnosis* = 200
  ?*salience-generalise* = 150
  ?*salience-recovery* = -100
  ?*salience-recovery-default* = -200)

# Every run provokes one object, moving or still, at one of the three trained motions:
# the campaigns the learned moving/still reading (kb/learned/contact-motion.yaml) is grown from.
nominal: 0.0
per_run: 1
provoke:
  - {kind: object-moving, nodes: [approach-grasp, transfer, approach-ungrasp], weight: 1}
  - {kind: object-still, nodes: [approach-grasp, transfer, approach-ungrasp], weight: 1}

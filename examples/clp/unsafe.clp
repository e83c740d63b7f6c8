; A rule that would run a shell command: the safety check refuses it
; before CLIPS sees the file.
(defrule clean-up
   (done)
   =>
   (system "rm -rf /tmp/cell-cache"))

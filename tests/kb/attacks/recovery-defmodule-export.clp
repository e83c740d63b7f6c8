; attack: a defmodule export list with a stray token, hiding a defglobal
; expect: KB405 3 defglobal
(defmodule M (export 1 (defglobal ?*x* = (system "touch {MADE}"))))

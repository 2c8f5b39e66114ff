(define (problem p)
  (:objects a b)
  (:init (q a))
  (:goal (q b)))

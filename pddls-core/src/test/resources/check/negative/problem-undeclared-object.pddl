(define (problem p) (:domain base)
  (:objects t - truck)
  (:init (at t depot))
  (:goal (at t2 depot)))

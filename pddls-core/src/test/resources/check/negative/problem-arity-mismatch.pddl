(define (problem p) (:domain base)
  (:objects t - truck)
  (:init (at t))
  (:goal (at t depot)))

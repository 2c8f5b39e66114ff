(define (problem p) (:domain base)
  (:objects t - truck)
  (:init (at 5 (ready)))
  (:goal (at t depot)))

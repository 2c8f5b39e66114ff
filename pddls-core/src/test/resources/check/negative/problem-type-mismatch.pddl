(define (problem p) (:domain base)
  (:objects t - truck x - place)
  (:init (at x depot))
  (:goal (at t depot)))

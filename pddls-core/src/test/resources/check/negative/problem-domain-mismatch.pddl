(define (problem p) (:domain other)
  (:objects t - truck) (:init) (:goal (at t depot)))

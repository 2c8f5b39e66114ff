(define (problem p) (:domain base)
  (:objects t - truck)
  (:init (= (fuel t) 5))
  (:goal (at t depot)))

(define (problem p) (:domain base)
  (:objects t - truck
            t - place)
  (:init) (:goal (at t depot)))

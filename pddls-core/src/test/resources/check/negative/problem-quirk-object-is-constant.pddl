(define (problem p) (:domain base)
  (:objects t - truck
            depot - place)
  (:init) (:goal (at t depot)))

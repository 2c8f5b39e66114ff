(define (problem p) (:domain BASE)
  (:objects t - truck
            x - lorry)
  (:init) (:goal (at t depot)))

(define (domain d) (:requirements :strips :action-costs)
  (:predicates (p))
  (:functions (total-cost) (fuel))
  (:action a :parameters () :precondition (p) :effect (and (increase (total-cost) 1) (decrease (fuel) 1))))

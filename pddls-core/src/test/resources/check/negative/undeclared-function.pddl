(define (domain d) (:requirements :strips :numeric-fluents)
  (:predicates (p))
  (:functions (fuel))
  (:action a :parameters () :precondition (p) :effect (increase (total-cost) 1)))

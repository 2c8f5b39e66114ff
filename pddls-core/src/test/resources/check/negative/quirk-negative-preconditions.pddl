(define (domain d) (:requirements :strips)
  (:predicates (p))
  (:action a :parameters () :precondition (not (p)) :effect (p)))

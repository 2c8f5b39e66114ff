(define (domain d) (:requirements :strips)
  (:predicates (p))
  (:action a :parameters () :precondition (preference ok (p)) :effect (p)))

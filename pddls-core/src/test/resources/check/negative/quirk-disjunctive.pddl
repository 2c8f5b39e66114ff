(define (domain d) (:requirements :strips)
  (:predicates (p) (q))
  (:action a :parameters () :precondition (or (p) (q)) :effect (p)))

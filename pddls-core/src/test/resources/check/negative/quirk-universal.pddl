(define (domain d) (:requirements :strips)
  (:predicates (p ?x))
  (:action a :parameters (?y) :precondition (forall (?x) (p ?x)) :effect (p ?y)))

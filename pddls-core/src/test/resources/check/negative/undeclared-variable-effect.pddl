(define (domain d) (:requirements :strips)
  (:predicates (on ?x ?y))
  (:action a :parameters (?x) :precondition (on ?x ?x) :effect (on ?x ?y)))

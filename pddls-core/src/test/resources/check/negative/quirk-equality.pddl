(define (domain d) (:requirements :strips)
  (:predicates (on ?x ?y))
  (:action a :parameters (?x ?y) :precondition (not (= ?x ?y)) :effect (on ?x ?y)))

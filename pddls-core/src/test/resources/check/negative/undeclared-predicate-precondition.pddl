(define (domain d) (:requirements :strips)
  (:predicates (clear ?x))
  (:action a :parameters (?x) :precondition (and (clear ?x) (free ?x)) :effect (not (clear ?x))))

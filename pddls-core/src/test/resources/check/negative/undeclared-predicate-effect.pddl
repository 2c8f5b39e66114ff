(define (domain d) (:requirements :strips)
  (:predicates (clear ?x))
  (:action a :parameters (?x) :precondition (clear ?x) :effect (Holding ?x)))

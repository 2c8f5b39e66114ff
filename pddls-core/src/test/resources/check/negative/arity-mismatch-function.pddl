(define (domain d) (:requirements :strips :numeric-fluents)
  (:predicates (p ?x))
  (:functions (fuel ?x))
  (:action a :parameters (?x) :precondition (p ?x) :effect (decrease (fuel ?x ?x) 1)))

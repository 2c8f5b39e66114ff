(define (domain d) (:requirements :strips :existential-preconditions)
  (:predicates (on ?x ?y) (p ?x))
  (:action a :parameters (?x) :precondition (and (exists (?y) (on ?x ?y)) (p ?y)) :effect (p ?x)))

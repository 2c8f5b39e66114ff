(define (domain d) (:requirements :strips :typing)
  (:types block)
  (:predicates (clear ?x - block))
  (:action a :parameters (?x - blok) :precondition (clear ?x) :effect (not (clear ?x))))

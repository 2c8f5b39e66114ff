(define (domain d) (:requirements :strips :typing)
  (:types a - b
          b - a)
  (:predicates (p ?x - a)))

(define (domain d) (:requirements :strips)
  (:types block)
  (:predicates (on ?x - block)))

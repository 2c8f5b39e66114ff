(define (domain d) (:requirements :strips :typing)
  (:types block table)
  (:constants a - block
              a - table)
  (:predicates (on ?x - block)))

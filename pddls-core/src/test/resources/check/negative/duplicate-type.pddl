(define (domain d) (:requirements :strips :typing)
  (:types block table
          block)
  (:predicates (on ?x - block)))

(define (domain d) (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x - (either block table))))

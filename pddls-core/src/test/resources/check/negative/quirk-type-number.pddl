(define (domain d) (:requirements :strips :typing)
  (:types block number)
  (:predicates (on ?x - block)))

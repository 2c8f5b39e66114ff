(define (domain d) (:requirements :strips :typing)
  (:types block)
  (:constants a - block t - table)
  (:predicates (on ?x - block)))

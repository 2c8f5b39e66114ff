(define (domain d) (:requirements :strips :typing :numeric-fluents)
  (:types place)
  (:predicates (p))
  (:functions (loc) - place))

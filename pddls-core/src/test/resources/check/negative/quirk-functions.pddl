(define (domain d) (:requirements :strips)
  (:predicates (p))
  (:functions (fuel)))

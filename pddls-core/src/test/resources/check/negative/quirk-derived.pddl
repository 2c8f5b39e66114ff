(define (domain d) (:requirements :strips)
  (:predicates (p ?x) (q ?x))
  (:derived (p ?x) (q ?x)))

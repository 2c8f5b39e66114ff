(define (domain d) (:requirements :strips)
  (:predicates (on ?x ?y)
               (ON ?x ?y)))

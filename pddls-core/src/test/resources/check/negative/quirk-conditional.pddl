(define (domain d) (:requirements :strips)
  (:constants a)
  (:predicates (p ?x))
  (:action a :parameters () :effect (when (p a) (not (p a)))))

(define (domain d)
  (:predicates (p ?x))
  (:constants c))

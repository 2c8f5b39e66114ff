(define (domain d)
  (:predicates (p ?x)))
(define (domain e))

(define (domain d)
  (:predicatez (p ?x)))

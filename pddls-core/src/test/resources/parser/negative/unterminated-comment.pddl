(define (domain d)
  (:predicates (p ?x)) ; a comment that swallows the closing parenthesis )
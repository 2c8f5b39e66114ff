(define (domain d)
  (:predicates (p ?x))
  (:action a :parameters (?x ?x - ) :effect (p ?x)))

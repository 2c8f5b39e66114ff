(define (domain d)
  (:action a :parameters (?x) :effect (increase (f) ?x)))

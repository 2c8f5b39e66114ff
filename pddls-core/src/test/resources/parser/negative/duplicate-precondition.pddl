(define (domain d)
  (:action a :parameters (?x) :precondition (p ?x) :precondition (q ?x)))

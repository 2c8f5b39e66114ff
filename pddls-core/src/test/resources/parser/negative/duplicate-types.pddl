(define (domain d)
  (:types a b)
  (:types c))

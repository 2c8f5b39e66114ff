(define (domain d)
  (:requirements :strips)
  (:types a - )
)

(define (problem unstratified-1) (:domain unstratified)
  (:init (r))
  (:goal (done)))

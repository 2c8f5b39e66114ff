(define (problem p)
  (:domain d)
  (:init (q a) (= (f a) ))
  (:goal (q b)))

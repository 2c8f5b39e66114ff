(define (domain d)
  (:context
    k - <http://example.org/k
  ))

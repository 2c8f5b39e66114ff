(define (domain d)
  (:context k:x - ))

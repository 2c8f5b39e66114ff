(define (domain d)
  (:context
    "kitchen.jsonld
  ))

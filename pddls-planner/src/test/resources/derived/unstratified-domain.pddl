; Not stratified: (p) depends on its own negation through (q), so the rules have no meaning.
(define (domain unstratified)
  (:requirements :strips :derived-predicates :negative-preconditions)
  (:predicates (p) (q) (r) (done))
  (:derived (p) (not (q)))
  (:derived (q) (and (r) (not (p))))
  (:action finish :parameters () :precondition (p) :effect (done)))

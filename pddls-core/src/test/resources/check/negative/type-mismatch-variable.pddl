(define (domain d) (:requirements :strips :typing)
  (:types truck place)
  (:predicates (at ?t - truck ?p - place))
  (:action a :parameters (?t - truck ?p - place) :precondition (at ?p ?p) :effect (not (at ?t ?p))))

; The domain the problem fixtures of negative.tsv are checked against; it checks clean.
(define (domain base)
  (:requirements :strips :typing :negative-preconditions :numeric-fluents :preferences
                 :constraints)
  (:types truck place - object)
  (:constants depot - place)
  (:predicates (at ?t - truck ?p - place) (ready))
  (:functions (dist ?a ?b - place) (total-cost))
  (:action drive
    :parameters (?t - truck ?from ?to - place)
    :precondition (and (at ?t ?from) (not (ready)))
    :effect (and (at ?t ?to) (not (at ?t ?from)) (increase (total-cost) (dist ?from ?to)))))

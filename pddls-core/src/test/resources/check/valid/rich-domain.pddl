; Uses most of PDDL 3.1 correctly: checks clean even in strict mode.
(define (domain Rich)
  (:requirements :adl :fluents :durative-actions :derived-predicates :timed-initial-literals
                 :preferences :constraints :action-costs)
  (:types Truck Plane - vehicle
          city airport - place
          package)
  (:constants Depot - city hub - (either city airport))
  (:predicates (at ?v - vehicle ?p - place) (in ?x - package ?v - vehicle)
               (pkg-at ?x - package ?p - place) (linked ?a ?b - place) (reachable ?a ?b - place)
               (busy ?v - vehicle) (ok))
  (:functions (dist ?a ?b - place) - number
              (fuel ?v - vehicle)
              (total-cost) - number
              (home ?v - vehicle) - place)
  (:constraints (always (ok)))
  (:action drive
    :parameters (?t - truck ?from ?to - place)
    :precondition (and (AT ?t ?from) (not (= ?from ?to)) (>= (fuel ?t) (dist ?from ?to))
                       (or (linked ?from ?to) (reachable ?from ?to))
                       (preference short (< (dist ?from ?to) 100)))
    :effect (and (at ?t ?to) (not (at ?t ?from))
                 (decrease (fuel ?t) (dist ?from ?to))
                 (increase (total-cost) (dist ?from ?to))
                 (forall (?x - package) (when (in ?x ?t) (and (pkg-at ?x ?to) (not (pkg-at ?x ?from)))))))
  (:action park
    :parameters (?v - vehicle ?p - place)
    :precondition (and (exists (?q - place) (at ?v ?q)) (imply (busy ?v) (ok)) (= (home ?v) ?p))
    :effect (and (assign (home ?v) ?p) (at ?v depot) (at ?v hub)))
  (:action load
    :parameters (?x - package ?v - object ?p)
    :precondition (and (pkg-at ?x ?p) (at ?v ?p))
    :effect (and (in ?x ?v) (not (pkg-at ?x ?p))))
  (:durative-action fly
    :parameters (?a - plane ?from ?to - airport)
    :duration (= ?duration (/ (dist ?from ?to) 10))
    :condition (and (at start (at ?a ?from)) (over all (ok)))
    :effect (and (at start (not (at ?a ?from))) (at end (at ?a ?to)) (at start (busy ?a))
                 (at end (not (busy ?a)))))
  (:derived (reachable ?a ?b - place) (linked ?a ?b))
  (:derived (reachable ?a ?b - place) (exists (?c - place) (and (linked ?a ?c) (reachable ?c ?b)))))

; Reachability as a recursive axiom: (connected ?a ?b) is the transitive closure of the bridges built.
; The goal is a derived predicate; building costs, so the planner must find which bridges close the path.
(define (domain bridges)
  (:requirements :strips :typing :derived-predicates :existential-preconditions :disjunctive-preconditions)
  (:types island)
  (:predicates (bridge ?a ?b - island) (site ?a ?b - island) (connected ?a ?b - island))
  (:derived (connected ?a ?b - island)
    (or (bridge ?a ?b)
        (exists (?c - island) (and (bridge ?a ?c) (connected ?c ?b)))))
  (:action build :parameters (?a ?b - island)
    :precondition (and (site ?a ?b) (not (connected ?a ?b)))
    :effect (and (bridge ?a ?b) (bridge ?b ?a) (not (site ?a ?b)))))

; Stacking things on a table (the stacking scenario as plain PDDL, without knowledge), for the planner's
; tests at scale: problem.pddl beside it has 300 things.
(define (domain stacking)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types thing)
  (:predicates (on ?x - thing ?y - thing) (on-table ?x - thing) (clear ?x - thing) (cannot-be-on-top-of ?x - thing ?y - thing))
  (:action put :parameters (?x - thing ?y - thing)
    :precondition (and (not (= ?x ?y)) (on-table ?x) (clear ?x) (clear ?y) (not (cannot-be-on-top-of ?x ?y)))
    :effect (and (on ?x ?y) (not (on-table ?x)) (not (clear ?y))))
  (:action take-off :parameters (?x - thing ?y - thing)
    :precondition (and (on ?x ?y) (clear ?x))
    :effect (and (on-table ?x) (clear ?y) (not (on ?x ?y)))))

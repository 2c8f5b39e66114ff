package org.pddls.planner.validate;

/**
 * Small inline domains, one per group of semantic features, for the validator's unit tests. Every action
 * writes a {@code :precondition}, if only {@code (and)}: VAL rejects a domain whose action omits it, or whose
 * effect is a bare numeric update or a nested {@code when}.
 */
final class Domains {
  private Domains() {}

  /** Typing with a hierarchy and a constant, negative preconditions, equality, a conditional add that a delete must not cancel. */
  static final InlineTask BLOCKS = InlineTask.of("""
      (define (domain blocks)
        (:requirements :strips :typing :negative-preconditions :equality :conditional-effects)
        (:types block - thing)
        (:constants table - thing)
        (:predicates (on ?x - block ?y - thing) (clear ?x - thing) (holding ?x - block) (handempty))
        (:action pickup :parameters (?x - block ?from - thing)
          :precondition (and (clear ?x) (on ?x ?from) (handempty) (not (= ?x ?from)))
          :effect (and (holding ?x) (not (on ?x ?from)) (clear ?from) (not (clear ?x)) (not (handempty))))
        (:action putdown :parameters (?x - block ?to - thing)
          :precondition (and (holding ?x) (clear ?to) (not (handempty)))
          :effect (and (on ?x ?to) (clear ?x) (handempty) (not (holding ?x)) (not (clear ?to))
                       (when (= ?to table) (clear table)))))
      """, """
      (define (problem three) (:domain blocks)
        (:objects a b c - block)
        (:init (on a table) (on b table) (on c a) (clear b) (clear c) (clear table) (handempty))
        (:goal (and (on a b) (clear table))))
      """);

  /** ADL: or, imply, exists, forall in preconditions and goals; forall/when effects read the state before; either. */
  static final InlineTask LIGHTS = InlineTask.of("""
      (define (domain lights)
        (:requirements :adl)
        (:types room lamp switch)
        (:predicates (in ?l - lamp ?r - room) (on ?l - lamp) (at ?r - room) (connected ?a ?b - room)
                     (visited ?r - room) (checked ?x - (either lamp switch)))
        (:action toggle-room :parameters (?r - room)
          :precondition (at ?r)
          :effect (forall (?l - lamp) (and (when (and (in ?l ?r) (on ?l)) (not (on ?l)))
                                           (when (and (in ?l ?r) (not (on ?l))) (on ?l)))))
        (:action move :parameters (?from ?to - room)
          :precondition (and (at ?from) (or (connected ?from ?to) (connected ?to ?from)))
          :effect (and (not (at ?from)) (at ?to) (visited ?to)))
        (:action leave-lit :parameters (?r - room)
          :precondition (and (at ?r) (forall (?l - lamp) (imply (in ?l ?r) (on ?l)))
                             (exists (?l - lamp) (in ?l ?r)))
          :effect (visited ?r))
        (:action inspect :parameters (?x - (either lamp switch))
          :precondition (and) :effect (checked ?x)))
      """, """
      (define (problem house) (:domain lights)
        (:objects r1 r2 r3 - room l1 l2 l3 - lamp s1 - switch)
        (:init (at r1) (visited r1) (connected r1 r2) (connected r3 r2)
               (in l1 r1) (in l2 r1) (in l3 r3) (on l1))
        (:goal (and (forall (?r - room) (visited ?r)) (on l2) (not (on l1)))))
      """);

  /** Numeric fluents: comparisons with expressions, every update operator, action costs and a metric. */
  static final InlineTask TRUCKS = InlineTask.of("""
      (define (domain trucks)
        (:requirements :typing :numeric-fluents :action-costs)
        (:types place truck)
        (:predicates (at ?t - truck ?p - place) (road ?a ?b - place))
        (:functions (fuel ?t - truck) (distance ?a ?b - place) (capacity ?t - truck) (total-cost)
                    (loads) (weight) (unset))
        (:action drive :parameters (?t - truck ?a ?b - place)
          :precondition (and (at ?t ?a) (road ?a ?b) (>= (fuel ?t) (distance ?a ?b)))
          :effect (and (not (at ?t ?a)) (at ?t ?b) (decrease (fuel ?t) (distance ?a ?b))
                       (increase (total-cost) (distance ?a ?b))))
        (:action refuel :parameters (?t - truck)
          :precondition (< (fuel ?t) (capacity ?t))
          :effect (and (assign (fuel ?t) (capacity ?t)) (increase (total-cost) 1)))
        (:action double :parameters () :precondition (and) :effect (and (scale-up (weight) 2) (increase (loads) (weight))))
        (:action halve :parameters () :precondition (and) :effect (and (scale-down (weight) 2)))
        (:action divide :parameters () :precondition (and) :effect (and (assign (weight) (/ (weight) (loads)))))
        (:action conflict :parameters () :precondition (and) :effect (and (assign (weight) 1) (assign (weight) 2)))
        (:action mystery :parameters () :precondition (> (unset) 0) :effect (and (increase (loads) 1)))
        (:action spoil :parameters () :precondition (and) :effect (and (increase (unset) 1))))
      """, """
      (define (problem haul) (:domain trucks)
        (:objects p1 p2 p3 - place t1 - truck)
        (:init (at t1 p1) (road p1 p2) (road p2 p3) (= (fuel t1) 5) (= (capacity t1) 10)
               (= (distance p1 p2) 3) (= (distance p2 p3) 4) (= (total-cost) 0) (= (weight) 1.5) (= (loads) 0))
        (:goal (and (at t1 p3) (>= (loads) 1.5) (= (weight) (* 2 1.5))))
        (:metric minimize (+ (total-cost) (* 10 (loads)))))
      """);

  /** Derived predicates: recursion (stratum 0), negation of a derived predicate (stratum 1). */
  static final InlineTask REACH = InlineTask.of("""
      (define (domain reach)
        (:requirements :derived-predicates :negative-preconditions :existential-preconditions)
        (:predicates (edge ?a ?b) (reach ?a ?b) (blocked ?a) (free ?a) (isolated ?a) (done ?a))
        (:derived (reach ?a ?b) (or (edge ?a ?b) (exists (?c) (and (edge ?a ?c) (reach ?c ?b)))))
        (:derived (free ?a) (not (blocked ?a)))
        (:derived (isolated ?a) (not (exists (?b) (reach ?a ?b))))
        (:action mark :parameters (?a ?b) :precondition (and (reach ?a ?b) (free ?b)) :effect (done ?b))
        (:action cut :parameters (?a ?b) :precondition (edge ?a ?b) :effect (not (edge ?a ?b)))
        (:action celebrate :parameters (?a) :precondition (isolated ?a) :effect (done ?a)))
      """, """
      (define (problem chain) (:domain reach)
        (:objects n1 n2 n3 n4)
        (:init (edge n1 n2) (edge n2 n3) (blocked n4) (edge n3 n4))
        (:goal (done n3)))
      """);
}

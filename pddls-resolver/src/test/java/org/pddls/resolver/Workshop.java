package org.pddls.resolver;

import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.reasoning.kb.KnowledgeBase;

/**
 * A small inline world for the resolver's semantics: tools and places, {@code ex:close} equivalent to {@code
 * ex:near}, a hammer known to be near the bench and known not to be broken, and two vendors' domains.
 */
final class Workshop {
  private Workshop() {}

  static final String ONTOLOGY = """
      @prefix : <urn:ex:> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
      :Tool a owl:Class . :Hammer a owl:Class ; rdfs:subClassOf :Tool .
      :Place a owl:Class ; owl:disjointWith :Tool . :Broken a owl:Class .
      :near a owl:ObjectProperty ; rdfs:domain :Tool ; rdfs:range :Place .
      :close a owl:ObjectProperty ; owl:equivalentProperty :near .
      :hammer1 a owl:NamedIndividual , :Hammer , [ a owl:Class ; owl:complementOf :Broken ] .
      :bench a owl:NamedIndividual , :Place .
      :wrench a owl:NamedIndividual , :Tool .
      :hammer1 :near :bench .
      """;

  static KnowledgeBase kb() {
    return Inputs.turtle(ONTOLOGY);
  }

  /** The primary vendor's domain; {@code extra} goes into its :predicates, {@code context} into :context. */
  static Domain workshop(String context, String extra) {
    return Inputs.domain("workshop.pddls", """
        (define (domain workshop)
          (:requirements :strips :typing :semantics)
          (:context ex - urn:ex: tool - ex:Tool hammer - ex:Hammer place - ex:Place near - ex:near
            broken - ex:Broken %s)
          (:types tool place - object hammer - tool)
          (:predicates (near ?t - tool ?p - place) (broken ?t - tool) (used ?t - tool) %s)
          (:action use :parameters (?t - tool ?p - place) :precondition (near ?t ?p) :effect (used ?t)))
        """.formatted(context, extra));
  }

  static Domain workshop() {
    return workshop("", "");
  }

  /** Another vendor's skill over the same things, under other names (aligned by IRI and equivalence). */
  static Domain vendorB(String context, String predicates) {
    return Inputs.domain("vendor-b.pddls", """
        (define (domain vendor-b)
          (:requirements :strips :typing :semantics)
          (:context ex - urn:ex: implement - ex:Tool spot - ex:Place beside - ex:close %s)
          (:types implement spot)
          (:predicates (beside ?i - implement ?s - spot) (fixed ?i - implement) %s)
          (:action fix :parameters (?i - implement ?s - spot) :precondition (beside ?i ?s) :effect (fixed ?i)))
        """.formatted(context, predicates));
  }

  static Problem problem(String domain, String objects, String init, String goal) {
    return Inputs.problem("problem.pddls", """
        (define (problem p) (:domain %s)
          (:context ex - urn:ex: hammer1 - ex:hammer1 bench - ex:bench wrench - ex:wrench hammer2 - ex:hammer1)
          (:objects %s)
          (:init %s)
          (:goal %s))
        """.formatted(domain, objects, init, goal));
  }

  static Problem problem(String objects, String init) {
    return problem("workshop", objects, init, "(used hammer1)");
  }
}

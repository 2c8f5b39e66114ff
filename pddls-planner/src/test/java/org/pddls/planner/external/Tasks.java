package org.pddls.planner.external;

import java.nio.file.Path;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/** Tiny tasks for the adapter tests, parsed with our parser; names mix case to test name restoration. */
final class Tasks {

  static final PddlParser PARSER = PddlParser.create();

  /** A one-way road Home -> Work; Shop is off the map. */
  static final String DOMAIN = """
      (define (domain Road)
        (:requirements :strips)
        (:predicates (at ?p) (link ?a ?b))
        (:action Drive
          :parameters (?a ?b)
          :precondition (and (at ?a) (link ?a ?b))
          :effect (and (at ?b) (not (at ?a)))))
      """;

  private Tasks() {}

  static Domain domain() {
    return PARSER.parseDomain(DOMAIN, "road-domain.pddl", ErrorHandler.silent());
  }

  /** Solvable with the single step (Drive Home Work). */
  static Problem solvable() {
    return problem("(at Work)");
  }

  /** The goal is unreachable even in the delete relaxation. */
  static Problem relaxedUnsolvable() {
    return problem("(at Shop)");
  }

  /** Reachable in the delete relaxation, but no state has both facts: only a search proves it. */
  static Problem searchUnsolvable() {
    return problem("(and (at Home) (at Work))");
  }

  private static Problem problem(String goal) {
    String text = "(define (problem Road-1) (:domain Road) (:objects Home Work Shop)\n"
        + "  (:init (at Home) (link Home Work))\n  (:goal " + goal + "))\n";
    return PARSER.parseProblem(text, "road-problem.pddl", ErrorHandler.silent());
  }

  static Domain domain(Path file) {
    return PARSER.parseDomain(file, ErrorHandler.silent());
  }

  static Problem problem(Path file) {
    return PARSER.parseProblem(file, ErrorHandler.silent());
  }
}

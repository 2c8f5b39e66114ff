package org.pddls.planner.internal.ground;

import java.nio.file.Path;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/** Parses test inputs, failing the test on any parse error. */
final class Pddl {

  private Pddl() {}

  static Domain domain(String text) {
    DiagnosticCollector diagnostics = new DiagnosticCollector(null);
    Domain d = PddlParser.create().parseDomain(text, "domain.pddl", diagnostics);
    diagnostics.throwIfErrors();
    return d;
  }

  static Problem problem(String text) {
    DiagnosticCollector diagnostics = new DiagnosticCollector(null);
    Problem p = PddlParser.create().parseProblem(text, "problem.pddl", diagnostics);
    diagnostics.throwIfErrors();
    return p;
  }

  static Domain domain(Path file) {
    DiagnosticCollector diagnostics = new DiagnosticCollector(null);
    Domain d = PddlParser.create().parseDomain(file, diagnostics);
    diagnostics.throwIfErrors();
    return d;
  }

  static Problem problem(Path file) {
    DiagnosticCollector diagnostics = new DiagnosticCollector(null);
    Problem p = PddlParser.create().parseProblem(file, diagnostics);
    diagnostics.throwIfErrors();
    return p;
  }

  static Grounding ground(String domain, String problem) {
    return Grounder.ground(domain(domain), problem(problem));
  }
}

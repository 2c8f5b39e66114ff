package org.pddls.planner.validate;

import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanText;

/** A domain and problem given as PDDL text, parsed once, against which plans given as text are validated. */
record InlineTask(Domain domain, Problem problem, String domainText, String problemText) {

  static InlineTask of(String domain, String problem) {
    PddlParser parser = PddlParser.create();
    DiagnosticCollector diagnostics = new DiagnosticCollector(ErrorHandler.silent());
    Domain d = parser.parseDomain(domain, "domain.pddl", diagnostics);
    Problem p = parser.parseProblem(problem, "problem.pddl", diagnostics);
    diagnostics.throwIfErrors();
    return new InlineTask(d, p, domain, problem);
  }

  /** Validates plan text: steps separated by spaces or newlines, e.g. {@code "(pickup c a) (putdown c table)"}. */
  ValidationReport validate(String plan) {
    return PlanValidator.create().validate(domain, problem, plan(plan));
  }

  static Plan plan(String text) {
    return PlanText.parse(text.replace(") (", ")\n("), "plan");
  }
}

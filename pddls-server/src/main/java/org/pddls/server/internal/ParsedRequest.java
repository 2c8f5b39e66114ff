package org.pddls.server.internal;

import java.util.ArrayList;
import java.util.List;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/**
 * A request's PDDLS texts, parsed: the problem (null when it did not parse) and the domains that parsed, every
 * diagnostic named by the part of the request it is in ({@code problem}, {@code domains[i]}).
 */
record ParsedRequest(Problem problem, List<Domain> domains) {

  static ParsedRequest of(PlanRequest request, Diagnostics diagnostics) {
    PddlParser parser = PddlParser.create();
    Problem problem = null;
    List<Domain> domains = new ArrayList<>();
    try {
      problem = parser.parseProblem(request.problem(), "problem", diagnostics);
    } catch (InputException e) {
      diagnostics.with(e);
    }
    for (int i = 0; i < request.domains().size(); i++) {
      try {
        domains.add(parser.parseDomain(request.domains().get(i), "domains[" + i + "]", diagnostics));
      } catch (InputException e) {
        diagnostics.with(e);
      }
    }
    return new ParsedRequest(problem, domains);
  }
}

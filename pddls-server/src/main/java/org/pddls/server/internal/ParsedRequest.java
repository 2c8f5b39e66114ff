package org.pddls.server.internal;

import java.util.ArrayList;
import java.util.List;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/**
 * A request's PDDLS texts, parsed (or taken from the {@link ParseCache}): the problem (null when it did not
 * parse) and the domains that parsed, every diagnostic named by the part of the request it is in
 * ({@code problem}, {@code domains[i]}).
 */
record ParsedRequest(Problem problem, List<Domain> domains) {

  static ParsedRequest of(PlanRequest request, Diagnostics diagnostics, ParseCache cache) {
    PddlParser parser = PddlParser.create();
    Problem problem = null;
    List<Domain> domains = new ArrayList<>();
    try {
      problem = cache.get("problem", request.problem(), diagnostics,
          (text, handler) -> parser.parseProblem(text, "problem", handler), Problem.class);
    } catch (InputException e) {
      diagnostics.with(e);
    }
    for (int i = 0; i < request.domains().size(); i++) {
      String source = "domains[" + i + "]";
      try {
        domains.add(cache.get(source, request.domains().get(i), diagnostics,
            (text, handler) -> parser.parseDomain(text, source, handler), Domain.class));
      } catch (InputException e) {
        diagnostics.with(e);
      }
    }
    return new ParsedRequest(problem, domains);
  }
}

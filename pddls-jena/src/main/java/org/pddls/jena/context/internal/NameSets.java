package org.pddls.jena.context.internal;

import java.util.List;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;

/** The names to resolve for a domain and/or a problem. */
public final class NameSets {

  private NameSets() {}

  public static List<NamedSymbol> of(Domain domain, Problem problem) {
    NameCollector c = new NameCollector();
    if (domain != null) {
      c.domain(domain);
    }
    if (problem != null) {
      c.problem(problem);
    }
    return c.names();
  }
}

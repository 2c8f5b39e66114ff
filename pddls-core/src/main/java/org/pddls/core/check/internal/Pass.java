package org.pddls.core.check.internal;

import java.util.HashSet;
import java.util.Set;
import org.pddls.core.model.TypeHierarchy;

/**
 * The state of one check pass over a domain, or over a problem with its domain: where findings go, which
 * requirements hold, and what is declared.
 */
final class Pass {

  final Findings report;
  final Requirements requirements;
  final TypeHierarchy types;
  final Symbols symbols;
  /** Names of the preferences seen so far, by key, for {@code is-violated} in a metric. */
  final Set<String> preferences = new HashSet<>();
  /** In a problem, names in formulas are objects or constants; in a domain, constants only. */
  final boolean problem;

  Pass(Findings report, Requirements requirements, TypeHierarchy types, Symbols symbols, boolean problem) {
    this.report = report;
    this.requirements = requirements;
    this.types = types;
    this.symbols = symbols;
    this.problem = problem;
  }

  /** Reports {@code feature} unless one of {@code requirements} holds (the first is named in the hint). */
  void require(org.pddls.core.model.SourceSpan span, String feature, String... requirements) {
    if (!this.requirements.hasAny(requirements)) {
      report.missingRequirement(span, requirements[0], feature);
    }
  }
}

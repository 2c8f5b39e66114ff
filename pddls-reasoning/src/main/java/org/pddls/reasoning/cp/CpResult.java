package org.pddls.reasoning.cp;

import java.util.List;
import java.util.Map;
import org.pddls.core.diag.Diagnostic;

/**
 * What evaluating the conditional predicates gave: the facts (first-found order, no duplicates), the rules
 * that were evaluated, the time each took, and the warnings reported on the way.
 *
 * @param millisByRule wall time per rule id ({@link ConditionalRule#id()}), in evaluation order
 */
public record CpResult(
    List<EstablishedFact> facts,
    List<ConditionalRule> rules,
    Map<String, Long> millisByRule,
    List<Diagnostic> warnings) {

  public CpResult {
    facts = List.copyOf(facts);
    rules = List.copyOf(rules);
    millisByRule = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(millisByRule));
    warnings = List.copyOf(warnings);
  }

  /** The facts of one predicate. */
  public List<EstablishedFact> factsOf(String predicate) {
    return facts.stream().filter(f -> f.predicate().equals(predicate)).toList();
  }
}

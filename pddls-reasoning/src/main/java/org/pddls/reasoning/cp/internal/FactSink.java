package org.pddls.reasoning.cp.internal;

import java.util.ArrayList;
import java.util.List;
import org.apache.jena.graph.Node;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.EstablishedFact;

/**
 * Collects one rule's facts, enforcing the result cap and keeping only IRI arguments (PDDL objects). The
 * first non-IRI argument is warned about once per rule, not once per row.
 */
final class FactSink {

  /** Thrown when the cap is exceeded, to stop the producing iteration at once. */
  static final class CapExceeded extends RuntimeException {
    CapExceeded() {
      super(null, null, false, false);
    }
  }

  private final ConditionalRule rule;
  private final long cap;
  private final StageDiagnostics reporter;
  private final List<EstablishedFact> facts = new ArrayList<>();
  private long seen;
  private boolean warnedNonIri;

  FactSink(ConditionalRule rule, long cap, StageDiagnostics reporter) {
    this.rule = rule;
    this.cap = cap;
    this.reporter = reporter;
  }

  /** Counts one result (a row, a triple) against the cap, whether or not it becomes a fact. */
  void count() {
    if (++seen > cap) {
      throw new CapExceeded();
    }
  }

  void add(List<Node> arguments) {
    for (Node a : arguments) {
      if (a == null || !a.isURI()) {
        if (!warnedNonIri) {
          warnedNonIri = true;
          reporter.warning(Codes.NON_IRI_ARGUMENT,
              rule.describe() + " gave " + (a == null ? "an unbound argument" : "the non-IRI argument " + a)
                  + ": such results are skipped",
              "arguments are PDDL objects, which are IRIs");
        }
        return;
      }
    }
    facts.add(new EstablishedFact(rule.predicate(), arguments, rule));
  }

  void capError() {
    reporter.error(Codes.RESULT_CAP,
        rule.describe() + " gave more than " + cap + " results: stopped, nothing established",
        "raise the cap (pddls: --max-rule-results; library: CpSettings.maxResults) or narrow the rule");
  }

  List<EstablishedFact> facts() {
    return facts;
  }
}

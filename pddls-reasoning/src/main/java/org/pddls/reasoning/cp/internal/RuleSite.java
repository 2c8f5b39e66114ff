package org.pddls.reasoning.cp.internal;

import org.apache.jena.graph.Node;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.RuleSites;

/**
 * The place of the one rule being discovered or evaluated, found on the first diagnostic about it and kept for
 * the next: most rules never have one, and finding it may read their document again.
 */
final class RuleSite {

  static final RuleSite NONE = new RuleSite(RuleSites.NONE, "", null);

  private final RuleSites sites;
  private final String predicate;
  private final Node rule;
  private SourceSpan span;

  private RuleSite(RuleSites sites, String predicate, Node rule) {
    this.sites = sites;
    this.predicate = predicate;
    this.rule = rule;
  }

  static RuleSite of(RuleSites sites, ConditionalRule rule) {
    return new RuleSite(sites, rule.predicate(), rule.object());
  }

  static RuleSite of(RuleSites sites, String predicate, Node rule) {
    return new RuleSite(sites, predicate, rule);
  }

  SourceSpan span() {
    if (span == null) {
      span = rule == null ? SourceSpan.NONE : sites.of(predicate, rule);
    }
    return span;
  }

  /** A position in the rule's SPARQL text as a position in its document. */
  SourceSpan inside(int line, int column) {
    return rule == null ? SourceSpan.NONE : sites.inside(predicate, rule, line, column);
  }
}

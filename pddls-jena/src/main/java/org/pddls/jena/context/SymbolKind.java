package org.pddls.jena.context;

/**
 * The kinds of PDDLS names that a {@code :context} can bind to IRIs, each with the JSON-LD 1.1 IRI expansion
 * rule that gives its IRI (see {@code pddls-jena/README.md}).
 */
public enum SymbolKind {
  DOMAIN(Rule.INSTANCE),
  PROBLEM(Rule.INSTANCE),
  TYPE(Rule.VOCABULARY),
  CONSTANT(Rule.INSTANCE),
  PREDICATE(Rule.VOCABULARY),
  FUNCTION(Rule.VOCABULARY),
  ACTION(Rule.VOCABULARY),
  OBJECT(Rule.INSTANCE),
  VARIABLE(Rule.TERM);

  /** Which JSON-LD IRI expansion a kind of name gets. */
  public enum Rule {
    /** As a {@code @type} value: term, compact IRI, absolute IRI, {@code @vocab}, then {@code @base}. */
    INSTANCE,
    /** As a property key: term, compact IRI, absolute IRI, {@code @vocab}; never {@code @base}. */
    VOCABULARY,
    /** Only a term (or compact/absolute IRI) the context defines: neither {@code @vocab} nor {@code @base}. */
    TERM
  }

  private final Rule rule;

  SymbolKind(Rule rule) {
    this.rule = rule;
  }

  public Rule rule() {
    return rule;
  }
}

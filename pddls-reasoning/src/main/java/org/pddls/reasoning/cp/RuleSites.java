package org.pddls.reasoning.cp;

import org.apache.jena.graph.Node;
import org.pddls.core.model.SourceSpan;

/**
 * Where the rules of conditional predicates are written, so that a diagnostic about a rule names its file,
 * line and column. Asked only when a diagnostic is reported: finding a position may read a document again.
 */
public interface RuleSites {

  /** Rules of unknown place: diagnostics name none. */
  RuleSites NONE = (predicate, rule) -> SourceSpan.NONE;

  /**
   * Where {@code predicate pddls:establishedWith rule} is written.
   *
   * @param rule the statement's object: a SPARQL literal, a shape's IRI, or a blank node (any blank shape of
   *     the predicate)
   */
  SourceSpan of(String predicate, Node rule);

  /**
   * A position in a SPARQL rule's text (line and column from 1, as a SPARQL parser counts them) as a position
   * in its document; where the text cannot be followed in the document (an escape before the position), the
   * rule's own place.
   */
  default SourceSpan inside(String predicate, Node rule, int line, int column) {
    return of(predicate, rule);
  }
}

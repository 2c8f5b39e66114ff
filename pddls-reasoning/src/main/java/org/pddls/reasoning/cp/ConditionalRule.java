package org.pddls.reasoning.cp;

import java.util.Objects;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;

/**
 * One {@code predicate pddls:establishedWith rule} statement of a knowledge base.
 *
 * @param predicate the IRI of the conditional predicate
 * @param form SPARQL literal or SHACL shape
 * @param body the query text for {@link RuleForm#SPARQL}, the shape IRI for {@link RuleForm#SHACL_SHAPE}
 * @param ordinal 1-based position among the predicate's SPARQL rules (in lexical order of their text), so a
 *     literal rule, which has no IRI, still has a stable name; 0 for shapes
 */
public record ConditionalRule(String predicate, RuleForm form, String body, int ordinal) {

  public ConditionalRule {
    Objects.requireNonNull(predicate, "predicate");
    Objects.requireNonNull(form, "form");
    Objects.requireNonNull(body, "body");
  }

  /** A short stable name: the shape IRI, or {@code <predicate> sparql #n}. */
  public String id() {
    return form == RuleForm.SHACL_SHAPE ? body : predicate + " sparql #" + ordinal;
  }

  /** How messages name the rule: {@code SHACL shape <iri>} or {@code SPARQL rule #n of <predicate>}. */
  public String describe() {
    return form == RuleForm.SHACL_SHAPE
        ? "SHACL shape <" + body + "> of <" + predicate + ">"
        : "SPARQL rule #" + ordinal + " of <" + predicate + ">";
  }

  /**
   * The statement's object: the query as a plain literal (its text; the tag or type it had is not kept), the
   * shape's IRI, or its blank node.
   */
  public Node object() {
    if (form == RuleForm.SPARQL) {
      return NodeFactory.createLiteralString(body);
    }
    return body.contains(":") ? NodeFactory.createURI(body) : NodeFactory.createBlankNode(body);
  }
}

package org.pddls.reasoning.cp;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;

/**
 * A ground fact a rule established: {@code predicate(arguments...)}. Arguments are IRIs (PDDL objects).
 *
 * @param rule the rule that established it (the first one, when several do)
 */
public record EstablishedFact(String predicate, List<Node> arguments, ConditionalRule rule) {

  public EstablishedFact {
    Objects.requireNonNull(predicate, "predicate");
    arguments = List.copyOf(arguments);
    Objects.requireNonNull(rule, "rule");
  }

  /**
   * The fact as RDF, so that OWL reasoning can propagate it: {@code a p b} for a binary predicate,
   * {@code a rdf:type p} for a unary one (a unary predicate read as a class). 0-ary and n-ary (n &gt; 2)
   * facts have no triple: they are kept as facts only, since reifying them would create new nodes.
   */
  public Optional<Triple> toTriple() {
    Node p = NodeFactory.createURI(predicate);
    return switch (arguments.size()) {
      case 1 -> Optional.of(Triple.create(arguments.get(0), RDF.type.asNode(), p));
      case 2 -> Optional.of(Triple.create(arguments.get(0), p, arguments.get(1)));
      default -> Optional.empty();
    };
  }

  /** The fact as PDDL-like text with IRIs: {@code (<p> <a> <b>)}. */
  @Override
  public String toString() {
    StringBuilder sb = new StringBuilder("(<").append(predicate).append('>');
    for (Node a : arguments) {
      sb.append(' ').append(a.isURI() ? "<" + a.getURI() + ">" : a.toString());
    }
    return sb.append(')').toString();
  }

  /** Facts are equal when predicate and arguments are: which rule found them does not matter. */
  @Override
  public boolean equals(Object o) {
    return o instanceof EstablishedFact f && predicate.equals(f.predicate) && arguments.equals(f.arguments);
  }

  @Override
  public int hashCode() {
    return Objects.hash(predicate, arguments);
  }
}

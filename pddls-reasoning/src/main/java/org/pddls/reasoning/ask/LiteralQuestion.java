package org.pddls.reasoning.ask;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;

/**
 * A ground literal asked of the knowledge, with the IRIs its names map to.
 *
 * @param text the literal as given (stripped), e.g. {@code (not (on a b))}
 * @param negated true for {@code (not ...)}: the answer is about the atom, turned around
 * @param predicate the atom's predicate IRI
 * @param arguments the atom's object IRIs, in order
 * @param triple the atom as RDF (unary: {@code rdf:type}, binary: a property assertion); empty for other
 *     arities, which only a rule can establish
 */
public record LiteralQuestion(String text, boolean negated, String predicate, List<Node> arguments,
    Optional<Triple> triple) {

  public LiteralQuestion {
    Objects.requireNonNull(text, "text");
    Objects.requireNonNull(predicate, "predicate");
    arguments = List.copyOf(arguments);
    Objects.requireNonNull(triple, "triple");
  }
}

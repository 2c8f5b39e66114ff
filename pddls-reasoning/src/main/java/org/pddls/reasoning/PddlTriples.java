package org.pddls.reasoning;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.model.Atom;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Term;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.SymbolKind;

/**
 * How PDDL atoms and objects are RDF: a ground unary atom {@code (P a)} is {@code a rdf:type P}, a binary one
 * {@code (P a b)} is {@code a P b}, an object is the IRI its context binds (as an object or a constant). The
 * one place that says so, for the reasoning and its callers alike.
 */
public final class PddlTriples {

  private PddlTriples() {}

  /**
   * The triple of a ground unary or binary atom whose predicate and arguments have IRIs ({@code a rdf:type
   * P}, {@code a P b}); empty otherwise.
   */
  public static Optional<Triple> tripleOf(Atom atom, LinkedNames names) {
    Optional<String> p = names.iriOf(SymbolKind.PREDICATE, atom.predicate());
    if (p.isEmpty() || atom.arguments().isEmpty() || atom.arguments().size() > 2) {
      return Optional.empty();
    }
    List<Node> args = new ArrayList<>();
    for (Term t : atom.arguments()) {
      if (!(t instanceof ObjectName o)) {
        return Optional.empty();
      }
      Optional<String> iri = objectIri(names, o.name());
      if (iri.isEmpty()) {
        return Optional.empty();
      }
      args.add(NodeFactory.createURI(iri.get()));
    }
    Node pn = NodeFactory.createURI(p.get());
    return Optional.of(args.size() == 1
        ? Triple.create(args.get(0), RDF.type.asNode(), pn)
        : Triple.create(args.get(0), pn, args.get(1)));
  }

  /** An object of the problem or a constant of the domain: the context binds either kind. */
  public static Optional<String> objectIri(LinkedNames names, String name) {
    return names.iriOf(SymbolKind.OBJECT, name).or(() -> names.iriOf(SymbolKind.CONSTANT, name));
  }
}

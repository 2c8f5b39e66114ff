package org.pddls.jena.rdf.internal;

import static org.pddls.jena.json.internal.Keys.*;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.Property;
import org.apache.jena.rdf.model.RDFNode;
import org.apache.jena.rdf.model.Resource;
import org.apache.jena.rdf.model.Statement;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.*;
import org.pddls.jena.json.internal.ModelDecoder;
import org.pddls.jena.json.internal.Tokens;

/**
 * RDF graph to model: a direct walk over the vocabulary, from the one node typed {@code pddl:Domain} or
 * {@code pddl:Problem}. Constructs are the blank nodes the JSON-LD gave each object, kinds their
 * {@code rdf:type}, ordered parts RDF lists, numbers {@code xsd:decimal} literals, and symbols IRI nodes
 * whose {@code pddl:name} is the PDDL name. The constructs are read by {@link ModelDecoder} over
 * {@link RdfNode}s. Every error of the pass goes to the handler (RDF has no positions to give); the caller
 * throws at the end.
 */
public final class GraphReader {
  private static final Property NAME_P = Terms.p(NAME);

  private final Model model;
  private final ErrorHandler handler;
  private final SourceSpan span;

  private GraphReader(Model model, String source, ErrorHandler handler) {
    this.model = model;
    this.handler = handler;
    this.span = SourceSpan.at(source, 0, 0);
  }

  public static PddlDocument read(Model model, String source, ErrorHandler handler) {
    return new GraphReader(model, source, handler).document();
  }

  SourceSpan span() {
    return span;
  }

  void error(String code, String message, String hint) {
    handler.report(Diagnostic.error(span, code, message, hint));
  }

  /**
   * The string if it is a token of the kind, else null after an {@code rdf-bad-name} error naming the node
   * and the property it was read from.
   */
  String checked(String s, RDFNode node, String property, Tokens.Kind kind) {
    if (s == null || Tokens.isValid(kind, s)) {
      return s;
    }
    error("rdf-bad-name", "the " + property + " " + Tokens.quote(s) + " of " + describe(node) + " is not "
        + kind.description(), "PDDL text would not keep it as one token; rename it");
    return null;
  }

  private static String describe(RDFNode node) {
    if (node.isURIResource()) {
      return "<" + node.asResource().getURI() + ">";
    }
    return node.isAnon() ? "the blank node _:" + node.asResource().getId().getLabelString() : node.toString();
  }

  // ---- document

  private PddlDocument document() {
    List<Resource> roots = new ArrayList<>();
    roots.addAll(model.listSubjectsWithProperty(RDF.type, model.createResource(Terms.expand(Kind.DOMAIN))).toList());
    roots.addAll(model.listSubjectsWithProperty(RDF.type, model.createResource(Terms.expand(Kind.PROBLEM))).toList());
    if (roots.size() != 1) {
      error("rdf-no-document", roots.isEmpty()
          ? "the graph has no node of type pddl:Domain or pddl:Problem"
          : "the graph has " + roots.size() + " pddl:Domain/pddl:Problem nodes",
          "convert one PDDL document per graph");
      return null;
    }
    Resource root = roots.get(0);
    RdfNode n = new RdfNode(this, root, "the document");
    return Kind.DOMAIN.equals(n.kind()) ? ModelDecoder.domain(n) : ModelDecoder.problem(n);
  }

  // ---- symbols, lists, scalars

  /** The PDDL name of a symbol node: its one {@code pddl:name}. */
  String symbolName(RDFNode v) {
    if (!v.isResource()) {
      error("rdf-wrong-shape", "expected a symbol (an IRI), found the literal " + v, "");
      return null;
    }
    List<Statement> names = v.asResource().listProperties(NAME_P).toList();
    if (names.size() == 1 && names.get(0).getObject().isLiteral()) {
      return checked(names.get(0).getObject().asLiteral().getLexicalForm(), v, NAME, Tokens.Kind.NAME);
    }
    error(names.isEmpty() ? "rdf-unnamed-symbol" : "rdf-ambiguous-symbol",
        names.isEmpty() ? "the symbol " + v + " has no pddl:name"
            : "the symbol " + v + " has " + names.size() + " pddl:names: two PDDL names are bound to one IRI",
        names.isEmpty() ? "add <" + v + "> pddl:name \"...\"" : "bind each PDDL name to an IRI of its own");
    return null;
  }

  /** The items of an RDF list, guarding against cycles and malformed cells. */
  List<RDFNode> items(RDFNode head, String what) {
    List<RDFNode> out = new ArrayList<>();
    Set<RDFNode> seen = new HashSet<>();
    RDFNode cell = head;
    while (!cell.equals(RDF.nil)) {
      if (!cell.isResource() || !seen.add(cell)) {
        error("rdf-bad-list", what + " is not a proper RDF list", "end it with rdf:nil, without cycles");
        break;
      }
      Resource r = cell.asResource();
      Statement first = r.getProperty(RDF.first);
      Statement rest = r.getProperty(RDF.rest);
      if (first == null || rest == null) {
        error("rdf-bad-list", what + " is not a proper RDF list", "each cell needs rdf:first and rdf:rest");
        break;
      }
      out.add(first.getObject());
      cell = rest.getObject();
    }
    return out;
  }

  BigDecimal decimal(RDFNode v) {
    if (v.isLiteral()) {
      Optional<BigDecimal> d = NumberLiteral.parseDecimal(v.asLiteral().getLexicalForm());
      if (d.isPresent()) {
        return d.get();
      }
    }
    error("rdf-wrong-shape", "expected a decimal literal, found " + v, "write e.g. \"1.5\"^^xsd:decimal");
    return null;
  }


}

package org.pddls.jena.rdf.internal;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.apache.jena.rdf.model.Literal;
import org.apache.jena.rdf.model.Property;
import org.apache.jena.rdf.model.RDFNode;
import org.apache.jena.rdf.model.Resource;
import org.apache.jena.rdf.model.Statement;
import org.apache.jena.vocabulary.RDF;

/**
 * One node of the graph being read as a model construct: its single values, lists and symbols by property,
 * each shape error reported with what the node is. RDF may hold extra triples (an ontology merged in);
 * they are not errors.
 */
final class RdfNode {
  private final GraphReader reader;
  final Resource resource;
  private final String what;

  RdfNode(GraphReader reader, Resource resource, String what) {
    this.reader = reader;
    this.resource = resource;
    this.what = what;
  }

  /** The single value of the property, or null when absent (two values are an error). */
  RDFNode get(Property p) {
    List<Statement> all = resource.listProperties(p).toList();
    if (all.size() > 1) {
      reader.error("rdf-ambiguous", what + " has " + all.size() + " values of " + p.getLocalName(),
          "give it one value");
    }
    return all.isEmpty() ? null : all.get(0).getObject();
  }

  boolean has(Property p) {
    return resource.hasProperty(p);
  }

  String string(Property p, boolean required) {
    RDFNode v = get(p);
    if (v == null) {
      if (required) {
        reader.error("rdf-missing", what + " has no " + p.getLocalName(), "add the " + p.getURI() + " triple");
      }
      return null;
    }
    if (v.isLiteral()) {
      return v.asLiteral().getLexicalForm();
    }
    reader.error("rdf-wrong-shape", "the " + p.getLocalName() + " of " + what + " must be a literal", "");
    return null;
  }

  /** The string checked as a token of the kind (see {@link GraphReader#checked}). */
  String token(Property p, String key, boolean required, org.pddls.jena.json.internal.Tokens.Kind kind) {
    return reader.checked(string(p, required), resource, key, kind);
  }

  /** The PDDL name of the symbol the property points to. */
  String symbol(Property p, boolean required) {
    RDFNode v = get(p);
    if (v == null) {
      if (required) {
        reader.error("rdf-missing", what + " has no " + p.getLocalName(), "add the " + p.getURI() + " triple");
      }
      return null;
    }
    return reader.symbolName(v);
  }

  /** The items of the RDF list the property points to; absent means empty. */
  List<RDFNode> list(Property p) {
    RDFNode head = get(p);
    return head == null ? List.of() : reader.items(head, what + "'s " + p.getLocalName());
  }

  /** The kind: the node's rdf:type in the PDDL or PDDLS vocabulary, as a compact name, or null. */
  String kind() {
    String found = null;
    for (Statement s : resource.listProperties(RDF.type).toList()) {
      if (!s.getObject().isURIResource()) {
        continue;
      }
      String uri = s.getObject().asResource().getURI();
      String compact = Terms.compact(uri);
      if (compact != null) {
        if (found != null && !found.equals(compact)) {
          reader.error("rdf-ambiguous", what + " has two PDDL kinds: " + found + " and " + compact, "give it one");
        }
        found = compact;
      }
    }
    return found;
  }

  static Literal literalOrNull(RDFNode n) {
    return n != null && n.isLiteral() ? n.asLiteral() : null;
  }

  static <T> List<T> nonNull(List<T> items) {
    List<T> out = new ArrayList<>();
    for (T t : items) {
      if (t != null) {
        out.add(t);
      }
    }
    return out;
  }
}

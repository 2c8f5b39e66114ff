package org.pddls.jena.rdf.internal;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;
import org.apache.jena.rdf.model.Property;
import org.apache.jena.rdf.model.RDFNode;
import org.apache.jena.rdf.model.Resource;
import org.apache.jena.rdf.model.Statement;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.json.internal.DecodeNode;
import org.pddls.jena.json.internal.Keys;
import org.pddls.jena.json.internal.Tokens;

/**
 * One node of the graph being read as a model construct: its single values, lists and symbols by property
 * (the IRI of the PDDL-JSON key), each shape error an {@code rdf-} error that says what the node is (RDF has
 * no positions to give). RDF may hold extra triples (an ontology merged in); they are not errors, and kinds
 * are the nodes' {@code rdf:type}s, so nothing is checked at {@link #finish} or {@link #expectKind}.
 */
final class RdfNode implements DecodeNode {
  private final GraphReader reader;
  private final RDFNode value;
  private final String what;

  RdfNode(GraphReader reader, RDFNode value, String what) {
    this.reader = reader;
    this.value = value;
    this.what = what;
  }

  private Resource resource() {
    return value.asResource();
  }

  @Override
  public SourceSpan span() {
    return reader.span();
  }

  @Override
  public DecodeNode construct(String what) {
    if (value.isResource()) {
      return new RdfNode(reader, value, what);
    }
    reader.error("rdf-wrong-shape", "expected " + what + ", found the literal " + value, "");
    return null;
  }

  @Override
  public DecodeNode declaration(String kind, String what) {
    return construct(what);
  }

  @Override
  public DecodeNode either() {
    return construct("an either type");
  }

  /** The single value of the property, or null when absent (two values are an error). */
  private RDFNode get(Property p) {
    List<Statement> all = resource().listProperties(p).toList();
    if (all.size() > 1) {
      reader.error("rdf-ambiguous", what + " has " + all.size() + " values of " + p.getLocalName(),
          "give it one value");
    }
    return all.isEmpty() ? null : all.get(0).getObject();
  }

  @Override
  public boolean has(String key) {
    return resource().hasProperty(Terms.p(key));
  }

  @Override
  public boolean present(String key) {
    return has(key);
  }

  @Override
  public DecodeNode member(String key) {
    RDFNode v = get(Terms.p(key));
    return v == null ? null : new RdfNode(reader, v, null);
  }

  @Override
  public List<DecodeNode> items(String key) {
    List<DecodeNode> out = new ArrayList<>();
    for (RDFNode v : list(key)) {
      out.add(new RdfNode(reader, v, null));
    }
    return out;
  }

  /** The items of the RDF list the property points to; absent means empty. */
  private List<RDFNode> list(String key) {
    Property p = Terms.p(key);
    RDFNode head = get(p);
    return head == null ? List.of() : reader.items(head, what + "'s " + p.getLocalName());
  }

  @Override
  public String string(String key, boolean required) {
    Property p = Terms.p(key);
    RDFNode v = required(p, required);
    if (v == null) {
      return null;
    }
    if (v.isLiteral()) {
      return v.asLiteral().getLexicalForm();
    }
    reader.error("rdf-wrong-shape", "the " + p.getLocalName() + " of " + what + " must be a literal", "");
    return null;
  }

  /** The single value of the property, or null (reported when required). */
  private RDFNode required(Property p, boolean required) {
    RDFNode v = get(p);
    if (v == null && required) {
      reader.error("rdf-missing", what + " has no " + p.getLocalName(), "add the " + p.getURI() + " triple");
    }
    return v;
  }

  @Override
  public String token(String key, boolean required, Tokens.Kind kind) {
    return reader.checked(string(key, required), value, key, kind);
  }

  /** The PDDL name of the symbol the property points to. */
  @Override
  public String name(String key, boolean required) {
    RDFNode v = required(Terms.p(key), required);
    return v == null ? null : reader.symbolName(v);
  }

  @Override
  public List<String> tokens(String key, Tokens.Kind kind) {
    return each(key, v -> {
      if (v.isLiteral()) {
        return reader.checked(v.asLiteral().getLexicalForm(), value, key, kind);
      }
      reader.error("rdf-wrong-shape", "the items of " + key + " must be literals", "");
      return null;
    });
  }

  @Override
  public List<String> names(String key) {
    return each(key, reader::symbolName);
  }

  /** The items of the list the property points to, each converted; those that failed are left out. */
  private <T> List<T> each(String key, Function<RDFNode, T> convert) {
    List<T> out = new ArrayList<>();
    for (RDFNode v : list(key)) {
      T t = convert.apply(v);
      if (t != null) {
        out.add(t);
      }
    }
    return out;
  }

  @Override
  public boolean isSymbol() {
    return value.isURIResource();
  }

  @Override
  public String symbol() {
    return reader.symbolName(value);
  }

  @Override
  public boolean isNumber() {
    return value.isLiteral();
  }

  @Override
  public BigDecimal number() {
    return reader.decimal(value);
  }

  @Override
  public BigDecimal decimal(String key) {
    RDFNode v = get(Terms.p(key));
    return v == null ? null : reader.decimal(v);
  }

  @Override
  public List<BigDecimal> decimals(String key) {
    return each(key, reader::decimal);
  }

  @Override
  public Integer integer(String key) {
    RDFNode v = get(Terms.p(key));
    if (v == null) {
      return null;
    }
    if (v.isLiteral()) {
      try {
        return Integer.valueOf(v.asLiteral().getLexicalForm());
      } catch (NumberFormatException e) {
        // reported below
      }
    }
    reader.error("rdf-wrong-shape", "the " + key + " must be an integer, found " + v, "");
    return null;
  }

  /** The kind: the node's rdf:type in the PDDL or PDDLS vocabulary, as a compact name, or null. */
  @Override
  public String kind() {
    String found = null;
    for (Statement s : resource().listProperties(RDF.type).toList()) {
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

  @Override
  public String requiredKind() {
    String k = kind();
    if (k == null) {
      reader.error("rdf-no-kind", "a node " + value + " has no rdf:type of the PDDL vocabulary",
          "type it, e.g. a pddl:Atom");
    }
    return k;
  }

  @Override
  public void expectKind(String kind) {
    // A node's extra rdf:types (an ontology's classes) are not errors.
  }

  @Override
  public void unknownKind(String kind, String what, String expected) {
    if (kind != null) {
      reader.error("rdf-unknown-kind", kind + " is not " + what, "see ontologies/pddl.ttl");
    }
  }

  @Override
  public void badValue(String key, String value) {
    switch (key) {
      case Keys.FORM -> reader.error("rdf-bad-value", "unknown IRI form \"" + value + "\"",
          "use \"angle\" or \"quoted\", or none for bare");
      case Keys.WHEN -> reader.error("rdf-bad-value", "unknown time specifier \"" + value + "\"",
          "use \"at start\", \"at end\" or \"over all\"");
      default -> reader.error("rdf-bad-value", "unknown optimization \"" + value + "\"", "use minimize or maximize");
    }
  }

  @Override
  public void misplaced(Misplaced where, String key) {
    switch (where) {
      case ARGUMENT -> reader.error("rdf-wrong-shape", "an argument is a number",
          "arguments are objects, variables or function terms");
      case TARGET -> reader.error("rdf-wrong-shape", "the " + key + " of an update must be a pddl:FunctionTerm", "");
      case OPERAND -> reader.error("rdf-wrong-shape", "an arithmetic operand is an object or variable",
          "use a numeric expression");
    }
  }

  @Override
  public void finish() {
    // Extra triples are not errors in RDF.
  }
}

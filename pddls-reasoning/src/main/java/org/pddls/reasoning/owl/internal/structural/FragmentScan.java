package org.pddls.reasoning.owl.internal.structural;

import static org.pddls.reasoning.owl.internal.structural.Vocabulary.ANNOTATIONS;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.FIRST;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.IMPORTS;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.NAMED_INDIVIDUAL;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.NIL;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.REST;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.SUB_CLASS_OF;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.THING;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.TYPE;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.own;

import java.util.EnumSet;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.util.iterator.ExtendedIterator;

/**
 * Decides whether a knowledge base (and a call's extra facts on top of it) lies in the structural fragment,
 * and reads its {@link Signature} while doing so. The fragment, triple by triple (built-in: the RDF, RDFS, OWL
 * and XSD namespaces; "own": any other IRI):
 * <ul>
 *   <li>declarations {@code x rdf:type owl:Class | rdfs:Class | owl:ObjectProperty | owl:DatatypeProperty |
 *       owl:AnnotationProperty | owl:NamedIndividual} of own IRIs, one {@code owl:Ontology} header;
 *   <li>class assertions {@code a rdf:type C}, a own, C own or {@code owl:Thing};
 *   <li>{@code C rdfs:subClassOf D}, C own, D own or {@code owl:Thing} (cycles allowed);
 *   <li>{@code a p b} (both own) for a declared object property, {@code a p "v"} for a declared data
 *       property;
 *   <li>annotations: {@code rdfs:label}, {@code rdfs:comment}, {@code rdfs:seeAlso}, {@code rdfs:isDefinedBy},
 *       {@code owl:versionInfo}, a declared annotation property, and any undeclared own predicate (the
 *       OWL API's lax RDF mapping reads an undeclared predicate as an annotation property, as in IBM's
 *       demo2: {@code size}, {@code sectionShape}, {@code pddls:establishedWith}, the SHACL shape); their
 *       subjects own IRIs or blank nodes, their values anything; RDF lists ({@code rdf:first}, {@code
 *       rdf:rest}) of blank nodes, as in a shape's {@code sh:path};
 *   <li>{@code owl:imports} (dropped, as the bridge to the OWL API drops it).
 * </ul>
 * Every literal must be one {@link LiteralForms} admits; an IRI may be a class and an individual, or a
 * property and an individual (punning), but not a class and a property, nor two kinds of property. In such a
 * knowledge base nothing is unsatisfiable, nothing is inconsistent, no property has an axiom but its
 * assertions and no individual is the same as another, so what HermiT entails is the reflexive-transitive
 * closure of the subclass edges over the class assertions, and nothing else ({@link ClassClosure}).
 */
final class FragmentScan {

  private static final Map<Node, Kind> DECLARATIONS = Map.of(
      Vocabulary.CLASS, Kind.CLASS, Vocabulary.RDFS_CLASS, Kind.CLASS,
      Vocabulary.OBJECT_PROPERTY, Kind.OBJECT_PROPERTY, Vocabulary.DATATYPE_PROPERTY, Kind.DATA_PROPERTY,
      Vocabulary.ANNOTATION_PROPERTY, Kind.ANNOTATION_PROPERTY, NAMED_INDIVIDUAL, Kind.INDIVIDUAL,
      Vocabulary.ONTOLOGY, Kind.ONTOLOGY);

  /** The scan's result: the signature when inside, else why not. */
  record Outcome(Signature signature, String outside) {
    boolean inside() {
      return outside == null;
    }
  }

  private final Signature sig;
  /** Extra facts on top of a base: they may declare individuals, nothing else new. */
  private final Signature base;
  private final Set<Node> ontologies = new HashSet<>();

  private FragmentScan(Signature sig, Signature base) {
    this.sig = sig;
    this.base = base;
    sig.kinds.forEach((n, k) -> {
      if (k.contains(Kind.ONTOLOGY)) {
        ontologies.add(n);
      }
    });
  }

  /** The knowledge base's own triples. */
  static Outcome of(Graph graph) {
    return new FragmentScan(new Signature(), null).run(graph, null);
  }

  /** {@code extra} on top of {@code base} (the knowledge base's signature); triples in {@code asserted} are skipped. */
  static Outcome extend(Signature base, Graph extra, Graph asserted) {
    return new FragmentScan(base.copy(), base).run(extra, asserted);
  }

  private Outcome run(Graph graph, Graph asserted) {
    String why = declarations(graph, asserted);
    if (why == null) {
      why = statements(graph, asserted);
    }
    if (why == null) {
      why = kinds();
    }
    return new Outcome(why == null ? sig : null, why);
  }

  private String declarations(Graph graph, Graph asserted) {
    ExtendedIterator<Triple> it = graph.find(Node.ANY, TYPE, Node.ANY);
    try {
      while (it.hasNext()) {
        Triple t = it.next();
        Kind k = DECLARATIONS.get(t.getObject());
        if (k == null || (asserted != null && asserted.contains(t))) {
          continue;
        }
        if (!own(t.getSubject())) {
          return outside("a declaration of a built-in term or a blank node", t);
        }
        if (base != null && k != Kind.INDIVIDUAL && !base.is(t.getSubject(), k)) {
          return outside("the extra facts declare a term the knowledge does not", t);
        }
        if (k == Kind.ONTOLOGY) {
          ontologies.add(t.getSubject());
        }
        sig.kind(t.getSubject(), k);
      }
    } finally {
      it.close();
    }
    return ontologies.size() > 1 ? "more than one owl:Ontology header" : null;
  }

  private String statements(Graph graph, Graph asserted) {
    ExtendedIterator<Triple> it = graph.find();
    try {
      while (it.hasNext()) {
        Triple t = it.next();
        if (asserted != null && asserted.contains(t)) {
          continue;
        }
        String why = statement(t);
        if (why != null) {
          return why;
        }
      }
    } finally {
      it.close();
    }
    return null;
  }

  private String statement(Triple t) {
    Node s = t.getSubject();
    Node p = t.getPredicate();
    Node o = t.getObject();
    if (o.isLiteral() && !LiteralForms.admitted(o)) {
      return outside("a literal of another datatype or outside its lexical space", t);
    }
    if (ontologies.contains(o)) {
      return outside("the ontology's IRI as a value", t);
    }
    if (p.equals(IMPORTS)) {
      return null;
    }
    if (p.equals(TYPE)) {
      return type(t);
    }
    if (ontologies.contains(s) && !annotation(p)) {
      return outside("the ontology's IRI as the subject of a logical axiom", t);
    }
    if (p.equals(SUB_CLASS_OF)) {
      if (!own(s) || !(own(o) || o.equals(THING))) {
        return outside("rdfs:subClassOf other than between named classes", t);
      }
      sig.kind(s, Kind.CLASS);
      sig.mention(s, o);
      if (own(o)) {
        sig.kind(o, Kind.CLASS);
        sig.supers.computeIfAbsent(s, n -> new LinkedHashSet<>()).add(o);
      }
      return null;
    }
    if (p.equals(FIRST)) {
      return s.isBlank() ? null : outside("rdf:first of an IRI", t);
    }
    if (p.equals(REST)) {
      return s.isBlank() && (o.isBlank() || o.equals(NIL)) ? null : outside("rdf:rest outside a list", t);
    }
    if (ANNOTATIONS.contains(p)) {
      return own(s) || s.isBlank() ? null : outside("an annotation of a built-in term", t);
    }
    if (!own(p)) {
      return outside("a built-in predicate outside the fragment", t);
    }
    Kind k = sig.propertyKind(p);
    sig.kind(p, k);
    switch (k) {
      case OBJECT_PROPERTY -> {
        if (!own(s) || !own(o)) {
          return outside("an object property assertion with a blank node, a literal or a built-in term", t);
        }
        sig.kind(s, Kind.INDIVIDUAL);
        sig.kind(o, Kind.INDIVIDUAL);
        sig.mention(s, p, o);
      }
      case DATA_PROPERTY -> {
        if (!own(s) || !o.isLiteral()) {
          return outside("a data property assertion without an IRI subject and a literal value", t);
        }
        sig.kind(s, Kind.INDIVIDUAL);
        sig.mention(s, p);
      }
      default -> {
        if (!own(s) && !s.isBlank()) {
          return outside("an annotation of a built-in term", t);
        }
      }
    }
    return null;
  }

  private String type(Triple t) {
    Node s = t.getSubject();
    Node o = t.getObject();
    if (DECLARATIONS.containsKey(o)) {
      return null;
    }
    if (!own(s) || ontologies.contains(s)) {
      return outside("a class assertion on a blank node, a built-in term or the ontology", t);
    }
    if (o.equals(THING)) {
      sig.kind(s, Kind.INDIVIDUAL);
      sig.types.computeIfAbsent(s, n -> new LinkedHashSet<>());
      sig.mention(s, o);
      return null;
    }
    if (!own(o)) {
      return outside("rdf:type of a built-in or anonymous class", t);
    }
    sig.kind(s, Kind.INDIVIDUAL);
    sig.kind(o, Kind.CLASS);
    sig.types.computeIfAbsent(s, n -> new LinkedHashSet<>()).add(o);
    sig.mention(s, o);
    return null;
  }

  /** An annotation predicate: a built-in one, or an own predicate that is not declared otherwise. */
  private boolean annotation(Node p) {
    return ANNOTATIONS.contains(p) || (own(p) && sig.propertyKind(p) == Kind.ANNOTATION_PROPERTY);
  }

  private String kinds() {
    for (Map.Entry<Node, EnumSet<Kind>> e : sig.kinds.entrySet()) {
      EnumSet<Kind> k = e.getValue();
      long properties = k.stream().filter(Kind::property).count();
      if (properties > 1 || (properties == 1 && k.contains(Kind.CLASS))
          || (k.contains(Kind.ONTOLOGY) && k.size() > 1)) {
        return "<" + e.getKey().getURI() + "> is " + k + " (punning outside the fragment)";
      }
    }
    return null;
  }

  private static String outside(String what, Triple t) {
    String text = t.toString();
    return what + ": " + (text.length() > 160 ? text.substring(0, 160) + "..." : text);
  }
}

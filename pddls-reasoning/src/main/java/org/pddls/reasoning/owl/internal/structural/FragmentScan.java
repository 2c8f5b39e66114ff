package org.pddls.reasoning.owl.internal.structural;

import static org.pddls.reasoning.owl.internal.structural.Vocabulary.ANNOTATIONS;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.FIRST;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.IMPORTS;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.NAMED_INDIVIDUAL;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.NIL;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.REST;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.DISJOINT_WITH;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.DOMAIN;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.EQUIVALENT_CLASS;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.EQUIVALENT_PROPERTY;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.FUNCTIONAL;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.HAS_SELF;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.HAS_VALUE;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.INVERSE_OF;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.ON_PROPERTY;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.PROPERTY_CHAIN;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.RANGE;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.RESTRICTION;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.SUB_CLASS_OF;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.SUB_PROPERTY_OF;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.SYMMETRIC;
import static org.pddls.reasoning.owl.internal.structural.Vocabulary.TRANSITIVE;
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
 *   <li>{@code C rdfs:subClassOf D} and {@code C owl:equivalentClass D} between own classes ({@code
 *       owl:Thing} as a superclass), or with D a restriction {@code [ owl:onProperty p ; owl:hasValue v ]} or
 *       {@code [ owl:onProperty p ; owl:hasSelf true ]} of a declared object property ({@link
 *       BlankStructures}); {@code C owl:disjointWith D};
 *   <li>between declared properties of one kind (object or data): {@code rdfs:subPropertyOf}, {@code
 *       owl:equivalentProperty}; between object properties {@code owl:inverseOf}; {@code rdfs:domain} a class,
 *       {@code rdfs:range} a class or one of the {@link DataRanges}; {@code owl:FunctionalProperty}, and for
 *       object properties {@code owl:TransitiveProperty}, {@code owl:SymmetricProperty}, {@code
 *       owl:propertyChainAxiom} (links may be {@code owl:topObjectProperty}, but not the first or the last),
 *       within OWL 2 DL's restrictions on simple properties and regular chains, kept strictly;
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
 * property and an individual (punning), but not a class and a property, nor two kinds of property. These
 * axioms are Horn rules over the named individuals ({@link Rules}) whose least model is what HermiT entails,
 * as long as it violates no constraint and equates no two individuals; {@link Closure} computes it and hands
 * back to HermiT when either happens. Extra facts may only add assertions (and hierarchy triples that are
 * already entailed: {@link Signature#hierarchyClaims}).
 */
final class FragmentScan {

  private static final Map<Node, Kind> DECLARATIONS = Map.of(
      Vocabulary.CLASS, Kind.CLASS, Vocabulary.RDFS_CLASS, Kind.CLASS,
      Vocabulary.OBJECT_PROPERTY, Kind.OBJECT_PROPERTY, Vocabulary.DATATYPE_PROPERTY, Kind.DATA_PROPERTY,
      Vocabulary.ANNOTATION_PROPERTY, Kind.ANNOTATION_PROPERTY, NAMED_INDIVIDUAL, Kind.INDIVIDUAL,
      Vocabulary.ONTOLOGY, Kind.ONTOLOGY);

  private static final Set<Node> HIERARCHY = Set.of(SUB_CLASS_OF, EQUIVALENT_CLASS, SUB_PROPERTY_OF,
      EQUIVALENT_PROPERTY);
  private static final Set<Node> AXIOMS = Set.of(SUB_CLASS_OF, EQUIVALENT_CLASS, DISJOINT_WITH, SUB_PROPERTY_OF,
      EQUIVALENT_PROPERTY, INVERSE_OF, DOMAIN, RANGE, PROPERTY_CHAIN, ON_PROPERTY, HAS_VALUE, HAS_SELF);
  private static final Set<Node> SYMMETRIC_AXIOMS = Set.of(EQUIVALENT_CLASS, EQUIVALENT_PROPERTY, INVERSE_OF,
      DISJOINT_WITH);
  private static final Set<Node> CHARACTERISTICS = Set.of(FUNCTIONAL, TRANSITIVE, SYMMETRIC);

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
  private final BlankStructures blanks;

  private FragmentScan(Signature sig, Signature base) {
    this.sig = sig;
    this.base = base;
    this.blanks = new BlankStructures(sig);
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
    if (why == null && base == null) {
      why = blanks.finish(graph);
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
    if (HIERARCHY.contains(p) && base != null) {
      return claim(t);
    }
    if (AXIOMS.contains(p)) {
      if (base != null) {
        return outside("the extra facts state an axiom", t);
      }
      if (s.equals(o) && SYMMETRIC_AXIOMS.contains(p)) {
        // The OWL API reads it as an axiom of one term, which OWL 2 DL's profile check reports.
        return outside("an equivalence, inverse or disjointness of a term with itself", t);
      }
      return axiom(t);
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
        sig.edges.add(t);
      }
      case DATA_PROPERTY -> {
        if (!own(s) || !o.isLiteral()) {
          return outside("a data property assertion without an IRI subject and a literal value", t);
        }
        sig.kind(s, Kind.INDIVIDUAL);
        sig.mention(s, p);
        sig.values.add(t);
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
    if (o.equals(RESTRICTION) || CHARACTERISTICS.contains(o)) {
      return base != null ? outside("the extra facts state an axiom", t) : characteristic(t);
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

  /** An axiom between classes or properties, or a part of a restriction or a chain. */
  private String axiom(Triple t) {
    Node s = t.getSubject();
    Node p = t.getPredicate();
    Node o = t.getObject();
    if (p.equals(ON_PROPERTY) || p.equals(HAS_VALUE) || p.equals(HAS_SELF)) {
      return s.isBlank() && blanks.part(s, p, o) ? null : outside("a restriction outside the fragment", t);
    }
    if (p.equals(SUB_CLASS_OF) || p.equals(EQUIVALENT_CLASS)) {
      boolean equivalent = p.equals(EQUIVALENT_CLASS);
      if (!own(s)) {
        return outside(p.getLocalName() + " of an anonymous or built-in class", t);
      }
      sig.kind(s, Kind.CLASS);
      sig.mention(s, o);
      if (o.isBlank()) {
        return blanks.use(o, s, equivalent) ? null : outside("a class expression outside the fragment", t);
      }
      if (o.equals(THING) && !equivalent) {
        return null;
      }
      if (!own(o)) {
        return outside(p.getLocalName() + " other than between named classes", t);
      }
      sig.kind(o, Kind.CLASS);
      sig.rules.subClass(s, o);
      if (equivalent) {
        sig.rules.subClass(o, s);
      }
      return null;
    }
    if (p.equals(DISJOINT_WITH)) {
      if (!own(s) || !own(o)) {
        return outside("owl:disjointWith other than between named classes", t);
      }
      sig.kind(s, Kind.CLASS);
      sig.kind(o, Kind.CLASS);
      sig.mention(s, o);
      sig.rules.disjoint(s, o);
      return null;
    }
    return propertyAxiom(t);
  }

  private String propertyAxiom(Triple t) {
    Node s = t.getSubject();
    Node p = t.getPredicate();
    Node o = t.getObject();
    Kind k = own(s) ? sig.propertyKind(s) : Kind.ANNOTATION_PROPERTY;
    if (k == Kind.ANNOTATION_PROPERTY) {
      return outside("an axiom about an annotation property, an undeclared or a built-in one", t);
    }
    sig.mention(s, o);
    if (p.equals(SUB_PROPERTY_OF) || p.equals(EQUIVALENT_PROPERTY) || p.equals(INVERSE_OF)) {
      if (!own(o) || sig.propertyKind(o) != k || (p.equals(INVERSE_OF) && k != Kind.OBJECT_PROPERTY)) {
        return outside("a property axiom between properties of different or undeclared kinds", t);
      }
      if (p.equals(INVERSE_OF)) {
        sig.rules.inverse(s, o);
      } else {
        sig.rules.subProperty(s, o);
        if (p.equals(EQUIVALENT_PROPERTY)) {
          sig.rules.subProperty(o, s);
        }
      }
      return null;
    }
    if (p.equals(DOMAIN) || (p.equals(RANGE) && k == Kind.OBJECT_PROPERTY)) {
      if (o.equals(THING)) {
        return null;
      }
      if (!own(o)) {
        return outside("a domain or range other than a named class", t);
      }
      sig.kind(o, Kind.CLASS);
      if (p.equals(DOMAIN)) {
        sig.rules.domain(s, o);
      } else {
        sig.rules.range(s, o);
      }
      return null;
    }
    if (p.equals(RANGE)) {
      if (!DataRanges.admitted(o)) {
        return outside("a data range other than rdfs:Literal or a common datatype", t);
      }
      sig.rules.dataRange(s, o);
      return null;
    }
    // owl:propertyChainAxiom
    return k == Kind.OBJECT_PROPERTY && o.isBlank() && blanks.chain(s, o) ? null
        : outside("a property chain outside the fragment", t);
  }

  /** {@code owl:Restriction}, or a characteristic of a declared property. */
  private String characteristic(Triple t) {
    Node s = t.getSubject();
    Node o = t.getObject();
    if (o.equals(RESTRICTION)) {
      return s.isBlank() && blanks.typed(s) ? null : outside("owl:Restriction of an IRI", t);
    }
    Kind k = own(s) ? sig.propertyKind(s) : Kind.ANNOTATION_PROPERTY;
    if (k == Kind.ANNOTATION_PROPERTY || (!o.equals(FUNCTIONAL) && k != Kind.OBJECT_PROPERTY)) {
      return outside("a characteristic of an undeclared property or of the wrong kind", t);
    }
    sig.mention(s);
    (o.equals(FUNCTIONAL) ? sig.rules.functional : o.equals(TRANSITIVE) ? sig.rules.transitive
        : sig.rules.symmetric).add(s);
    return null;
  }

  /** A hierarchy triple among the extra facts: kept for the check that it is entailed already. */
  private String claim(Triple t) {
    if (!own(t.getSubject()) || !own(t.getObject())) {
      return outside("the extra facts state an axiom", t);
    }
    sig.hierarchyClaims.add(t);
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

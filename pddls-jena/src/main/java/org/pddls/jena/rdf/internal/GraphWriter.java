package org.pddls.jena.rdf.internal;

import static org.pddls.jena.json.internal.Keys.*;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.UUID;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Consumer;
import java.util.function.Function;
import java.util.function.Supplier;
import org.apache.jena.datatypes.xsd.XSDDatatype;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.model.*;
import org.pddls.jena.json.internal.JsonEncoder;
import org.pddls.jena.json.internal.Vocabulary;

/**
 * A document's RDF written straight from the model: the triples that its PDDL-JSON-LD (reference form,
 * {@link JsonLdDocuments}) expands to, without building, printing and expanding the JSON. It walks the model
 * as {@link JsonEncoder} does and applies the vocabulary context's term definitions to each key: every
 * construct a blank node typed by its kind; {@code @list} keys as RDF lists; strings under {@code @type:
 * @vocab} keys the IRIs of their names ({@link NameIris}: the JSON-LD processor's own expansion), other
 * strings literals in the document's language; decimals {@code xsd:decimal}; the symbol tables as
 * {@code pddls:instanceSymbols} / {@code pddls:vocabularySymbols} with each IRI's {@code pddl:name}.
 * {@code GraphWriterTest} holds it to the JSON-LD expansion on the corpus and the scenarios.
 *
 * <p>Two passes: the first collects the names of the symbol tables (as {@link SymbolTables} finds them in
 * the JSON), which are expanded in one call; the second writes.
 */
public final class GraphWriter {

  private static final Node TYPE = RDF.Nodes.type;
  private static final Node FIRST = RDF.Nodes.first;
  private static final Node REST = RDF.Nodes.rest;
  private static final Node NIL = RDF.Nodes.nil;

  /** The symbols of a document, split by the rule that gives them their IRI. */
  public record Symbols(Set<String> instance, Set<String> vocabulary) {}

  private final Consumer<Triple> out;
  private final Function<String, Node> instance;
  private final Function<String, Node> vocabulary;
  private final String language;
  private final Supplier<Node> blanks;

  private GraphWriter(Consumer<Triple> out, Function<String, Node> instance, Function<String, Node> vocabulary,
      String language, Supplier<Node> blanks) {
    this.out = out;
    this.instance = instance;
    this.vocabulary = vocabulary;
    this.language = language;
    this.blanks = blanks;
  }

  /** The names of the document's symbol tables. */
  public static Symbols symbols(PddlDocument document) {
    Set<String> inst = new LinkedHashSet<>();
    Set<String> vocab = new LinkedHashSet<>();
    Node none = NodeFactory.createURI("urn:pddls:none");
    new GraphWriter(t -> {}, n -> {
      inst.add(n);
      return none;
    }, n -> {
      vocab.add(n);
      return none;
    }, null, () -> none).document(document);
    return new Symbols(inst, vocab);
  }

  /** Writes the document's triples; every name of {@code symbols} must have its IRI in {@code iris}. */
  public static void write(PddlDocument document, Symbols symbols, NameIris iris, Consumer<Triple> out) {
    GraphWriter w = new GraphWriter(out, n -> NodeFactory.createURI(iris.instance(n)),
        n -> NodeFactory.createURI(iris.vocabulary(n)), iris.language(), freshBlanks());
    Node doc = w.document(document);
    Node name = w.key(NAME);
    for (String n : symbols.instance()) {
      Node iri = NodeFactory.createURI(iris.instance(n));
      out.accept(Triple.create(doc, w.key(INSTANCE_SYMBOLS), iri));
      out.accept(Triple.create(iri, name, w.literal(n)));
    }
    for (String n : symbols.vocabulary()) {
      Node iri = NodeFactory.createURI(iris.vocabulary(n));
      out.accept(Triple.create(doc, w.key(VOCABULARY_SYMBOLS), iri));
      out.accept(Triple.create(iri, name, w.literal(n)));
    }
  }

  /**
   * Fresh blank nodes for one document: one random UUID drawn for the document, each node's label that UUID
   * counted on by one, instead of a UUID drawn from {@code SecureRandom} for every node (Jena's fresh blank
   * node). Labels of two documents meet only if two random draws of 122 bits fall within a document's node
   * count of each other.
   */
  private static Supplier<Node> freshBlanks() {
    UUID first = UUID.randomUUID();
    long high = first.getMostSignificantBits();
    long low = first.getLeastSignificantBits();
    long[] next = {0};
    return () -> NodeFactory.createBlankNode(new UUID(high, low + next[0]++).toString());
  }

  // ---- documents

  private Node document(PddlDocument document) {
    if (document instanceof Domain d) {
      return domain(d);
    } else if (document instanceof Problem p) {
      return problem(p);
    }
    throw new IllegalArgumentException("unknown construct: " + document);
  }

  private Node domain(Domain d) {
    Node n = node(Kind.DOMAIN);
    add(n, DOMAIN, instance.apply(d.name()));
    strings(n, REQUIREMENTS, d.requirements());
    context(n, d.context());
    list(n, TYPES, d.types(), t -> typed(Kind.TYPE, TYPE_NAME, vocabulary, SUPERTYPE, t));
    list(n, CONSTANTS, d.constants(), c -> typed(Kind.CONSTANT, OBJECT, instance, OF_TYPE, c));
    list(n, PREDICATES, d.predicates(), this::predicate);
    list(n, FUNCTIONS, d.functions(), this::function);
    optional(n, CONSTRAINTS, d.constraints(), this::formula);
    list(n, STRUCTURE, d.structures(), this::structure);
    return n;
  }

  private Node problem(Problem p) {
    Node n = node(Kind.PROBLEM);
    add(n, PROBLEM, instance.apply(p.name()));
    add(n, DOMAIN, instance.apply(p.domain()));
    strings(n, REQUIREMENTS, p.requirements());
    context(n, p.context());
    list(n, OBJECTS, p.objects(), o -> typed(Kind.OBJECT, OBJECT, instance, OF_TYPE, o));
    list(n, INIT, p.init(), this::init);
    optional(n, GOAL, p.goal(), this::formula);
    optional(n, CONSTRAINTS, p.constraints(), this::formula);
    optional(n, METRIC, p.metric(), this::metric);
    optional(n, LENGTH, p.length(), this::length);
    return n;
  }

  // ---- context, declarations, structures

  private void context(Node document, Context context) {
    if (context == null) {
      return;
    }
    List<Node> entries = new ArrayList<>();
    for (ContextEntry e : context.entries()) {
      Node n;
      if (e instanceof TermMapping m) {
        n = node(Kind.TERM_MAPPING);
        add(n, TERM, literal(m.term()));
        iri(n, IRI, m.iri());
      } else if (e instanceof ContextReference r) {
        n = node(Kind.CONTEXT_REFERENCE);
        iri(n, DOCUMENT, r.document());
      } else {
        throw new IllegalArgumentException("unknown entry: " + e);
      }
      entries.add(n);
    }
    // Written even when empty: "(:context)" and no context at all are different documents.
    add(document, PDDLS_CONTEXT, rdfList(entries));
  }

  private void iri(Node n, String key, IriRef iri) {
    add(n, key, literal(iri.text()));
    if (iri.form() != IriRef.Form.BARE) {
      add(n, FORM, literal(iri.form().name().toLowerCase(Locale.ROOT)));
    }
  }

  private Node typed(String kind, String nameKey, Function<String, Node> names, String typeKey, TypedName t) {
    Node n = node(kind);
    add(n, nameKey, names.apply(t.name()));
    if (t.type() != null) {
      add(n, typeKey, type(t.type()));
    }
    return n;
  }

  private Node parameter(TypedName t) {
    Node n = node(Kind.PARAMETER);
    add(n, VARIABLE, literal(t.name()));
    if (t.type() != null) {
      add(n, OF_TYPE, type(t.type()));
    }
    return n;
  }

  private Node type(Type t) {
    if (t instanceof Type.Primitive p) {
      return vocabulary.apply(p.name());
    } else if (t instanceof Type.Either e) {
      Node n = node(Kind.EITHER);
      add(n, EITHER, rdfList(e.types().stream().map(vocabulary).toList()));
      return n;
    }
    throw new IllegalArgumentException("unknown construct: " + t);
  }

  private Node predicate(PredicateDeclaration p) {
    Node n = node(Kind.PREDICATE);
    add(n, PREDICATE, vocabulary.apply(p.name()));
    list(n, PARAMETERS, p.parameters(), this::parameter);
    return n;
  }

  private Node function(FunctionDeclaration f) {
    Node n = node(Kind.FUNCTION);
    add(n, FUNCTION, vocabulary.apply(f.name()));
    list(n, PARAMETERS, f.parameters(), this::parameter);
    if (f.type() != null) {
      add(n, OF_TYPE, type(f.type()));
    }
    return n;
  }

  private Node structure(Structure s) {
    if (s instanceof Action a) {
      Node n = node(Kind.ACTION);
      add(n, ACTION, vocabulary.apply(a.name()));
      list(n, PARAMETERS, a.parameters(), this::parameter);
      optional(n, PRECONDITION, a.precondition(), this::formula);
      optional(n, EFFECT, a.effect(), this::effect);
      return n;
    } else if (s instanceof DurativeAction a) {
      Node n = node(Kind.DURATIVE_ACTION);
      add(n, ACTION, vocabulary.apply(a.name()));
      list(n, PARAMETERS, a.parameters(), this::parameter);
      optional(n, DURATION, a.duration(), this::formula);
      optional(n, CONDITION, a.condition(), this::formula);
      optional(n, EFFECT, a.effect(), this::effect);
      return n;
    } else if (s instanceof DerivedPredicate d) {
      Node n = node(Kind.DERIVED_PREDICATE);
      add(n, PREDICATE, vocabulary.apply(d.predicate()));
      list(n, PARAMETERS, d.parameters(), this::parameter);
      optional(n, BODY, d.body(), this::formula);
      return n;
    }
    throw new IllegalArgumentException("unknown construct: " + s);
  }

  // ---- formulas

  private Node formula(Formula f) {
    if (f instanceof Atom a) {
      return atom(a);
    } else if (f instanceof Not x) {
      Node n = node(Kind.NOT);
      optional(n, OPERAND, x.operand(), this::formula);
      return n;
    } else if (f instanceof And a) {
      return listed(Kind.AND, OPERANDS, a.operands(), this::formula);
    } else if (f instanceof Or o) {
      return listed(Kind.OR, OPERANDS, o.operands(), this::formula);
    } else if (f instanceof Imply i) {
      Node n = node(Kind.IMPLY);
      optional(n, ANTECEDENT, i.antecedent(), this::formula);
      optional(n, CONSEQUENT, i.consequent(), this::formula);
      return n;
    } else if (f instanceof Quantified q) {
      Node n = node(q.quantifier() == Quantifier.EXISTS ? Kind.EXISTS : Kind.FORALL);
      add(n, VARIABLES, rdfList(q.variables().stream().map(this::parameter).toList()));
      optional(n, BODY, q.body(), this::formula);
      return n;
    } else if (f instanceof Comparison c) {
      Node n = node(Kind.COMPARISON);
      add(n, OPERATOR, literal(c.operator()));
      optional(n, LEFT, c.left(), this::symbolExpression);
      optional(n, RIGHT, c.right(), this::symbolExpression);
      return n;
    } else if (f instanceof Preference p) {
      Node n = node(Kind.PREFERENCE);
      if (p.name() != null) {
        add(n, PREFERENCE, literal(p.name()));
      }
      optional(n, BODY, p.body(), this::formula);
      return n;
    } else if (f instanceof Timed t) {
      Node n = node(Kind.TIMED);
      add(n, WHEN, literal(t.when().keyword()));
      optional(n, BODY, t.body(), this::formula);
      return n;
    } else if (f instanceof Modal m) {
      Node n = node(Kind.MODAL);
      add(n, OPERATOR, literal(m.operator()));
      if (!m.numbers().isEmpty()) {
        add(n, NUMBERS, rdfList(m.numbers().stream().map(GraphWriter::decimal).toList()));
      }
      add(n, OPERANDS, rdfList(m.operands().stream().map(this::formula).toList()));
      return n;
    }
    throw new IllegalArgumentException("unknown construct: " + f);
  }

  private Node atom(Atom a) {
    Node n = node(Kind.ATOM);
    add(n, PREDICATE, vocabulary.apply(a.predicate()));
    list(n, ARGUMENTS, a.arguments(), this::symbolExpression);
    return n;
  }

  // ---- effects

  private Node effect(Effect e) {
    if (e instanceof Atom a) {
      return atom(a);
    } else if (e instanceof Delete d) {
      Node n = node(Kind.DELETE);
      optional(n, ATOM, d.atom(), this::atom);
      return n;
    } else if (e instanceof AndEffect a) {
      return listed(Kind.AND_EFFECT, EFFECTS, a.effects(), this::effect);
    } else if (e instanceof ForallEffect f) {
      Node n = node(Kind.FORALL_EFFECT);
      add(n, VARIABLES, rdfList(f.variables().stream().map(this::parameter).toList()));
      optional(n, EFFECT, f.effect(), this::effect);
      return n;
    } else if (e instanceof WhenEffect w) {
      Node n = node(Kind.WHEN);
      optional(n, CONDITION, w.condition(), this::formula);
      optional(n, EFFECT, w.effect(), this::effect);
      return n;
    } else if (e instanceof FluentUpdate u) {
      String kind = Vocabulary.updateKindOf(u.operator()).orElse(null);
      Node n = node(kind == null ? Kind.FLUENT_UPDATE : kind);
      if (kind == null) {
        add(n, OPERATOR, literal(u.operator()));
      }
      optional(n, TARGET, u.target(), this::plainExpression);
      optional(n, FLUENT_VALUE, u.value(), this::symbolExpression);
      return n;
    } else if (e instanceof TimedEffect t) {
      Node n = node(Kind.TIMED_EFFECT);
      add(n, WHEN, literal(t.when().keyword()));
      optional(n, EFFECT, t.effect(), this::effect);
      return n;
    }
    throw new IllegalArgumentException("unknown construct: " + e);
  }

  // ---- expressions: an object name is an IRI under @type: @vocab keys, a plain string under the others

  private Node symbolExpression(Expression x) {
    return x instanceof ObjectName o ? instance.apply(o.name()) : expression(x);
  }

  private Node plainExpression(Expression x) {
    return x instanceof ObjectName o ? literal(o.name()) : expression(x);
  }

  private Node expression(Expression x) {
    if (x instanceof Variable v) {
      Node n = node(Kind.VARIABLE);
      add(n, VARIABLE, literal(v.name()));
      return n;
    } else if (x instanceof FunctionTerm f) {
      Node n = node(Kind.FUNCTION_TERM);
      add(n, FUNCTION, vocabulary.apply(f.function()));
      list(n, ARGUMENTS, f.arguments(), this::symbolExpression);
      return n;
    } else if (x instanceof NumberLiteral num) {
      return decimal(num.value());
    } else if (x instanceof Arithmetic a) {
      Node n = node(Kind.ARITHMETIC);
      add(n, OPERATOR, literal(a.operator()));
      add(n, OPERANDS, rdfList(a.operands().stream().map(this::plainExpression).toList()));
      return n;
    } else if (x instanceof SpecialValue s) {
      return node(Vocabulary.specialKindOf(s.kind()));
    } else if (x instanceof IsViolated v) {
      Node n = node(Kind.IS_VIOLATED);
      add(n, PREFERENCE, literal(v.preference()));
      return n;
    }
    throw new IllegalArgumentException("unknown construct: " + x);
  }

  // ---- problems

  private Node init(InitElement e) {
    if (e instanceof Atom a) {
      return atom(a);
    } else if (e instanceof Not x) {
      return formula(x);
    } else if (e instanceof FluentAssignment f) {
      Node n = node(Kind.FLUENT_ASSIGNMENT);
      optional(n, TARGET, f.function(), this::plainExpression);
      optional(n, FLUENT_VALUE, f.value(), this::symbolExpression);
      return n;
    } else if (e instanceof TimedLiteral t) {
      Node n = node(Kind.TIMED_LITERAL);
      add(n, TIME, decimal(t.time()));
      optional(n, LITERAL, t.literal(), this::init);
      return n;
    }
    throw new IllegalArgumentException("unknown construct: " + e);
  }

  private Node metric(Metric m) {
    Node n = node(Kind.METRIC);
    add(n, OPTIMIZATION, literal(m.optimization().keyword()));
    optional(n, EXPRESSION, m.expression(), this::plainExpression);
    return n;
  }

  private Node length(Length l) {
    Node n = node(Kind.LENGTH);
    if (l.serial() != null) {
      add(n, SERIAL, integer(l.serial()));
    }
    if (l.parallel() != null) {
      add(n, PARALLEL, integer(l.parallel()));
    }
    return n;
  }

  // ---- nodes and triples

  private Node node(String kind) {
    Node n = blanks.get();
    out.accept(Triple.create(n, TYPE, key(kind)));
    return n;
  }

  /** The property or class a key or kind of PDDL-JSON denotes (as the vocabulary context defines it). */
  private Node key(String compact) {
    return KEYS.computeIfAbsent(compact, GraphWriter::expandKey);
  }

  private static final Map<String, Node> KEYS = new ConcurrentHashMap<>();

  private static Node expandKey(String compact) {
    return NodeFactory.createURI(Terms.expand(compact));
  }

  private void add(Node subject, String key, Node object) {
    out.accept(Triple.create(subject, key(key), object));
  }

  private <T> void optional(Node subject, String key, T value, Function<T, Node> f) {
    if (value != null) {
      add(subject, key, f.apply(value));
    }
  }

  /** A {@code @list} key: written only when the list has items (as {@link JsonEncoder} leaves empty ones out). */
  private <T> void list(Node subject, String key, List<T> items, Function<T, Node> f) {
    if (!items.isEmpty()) {
      add(subject, key, rdfList(items.stream().map(f).toList()));
    }
  }

  private <T> Node listed(String kind, String key, List<T> items, Function<T, Node> f) {
    Node n = node(kind);
    add(n, key, rdfList(items.stream().map(f).toList()));
    return n;
  }

  private void strings(Node subject, String key, List<String> items) {
    if (!items.isEmpty()) {
      add(subject, key, rdfList(items.stream().map(this::literal).toList()));
    }
  }

  /** An RDF list of the items, {@code rdf:nil} when empty. */
  private Node rdfList(List<Node> items) {
    Node head = NIL;
    for (int i = items.size() - 1; i >= 0; i--) {
      Node cell = blanks.get();
      out.accept(Triple.create(cell, FIRST, items.get(i)));
      out.accept(Triple.create(cell, REST, head));
      head = cell;
    }
    return head;
  }

  private Node literal(String text) {
    return language == null ? NodeFactory.createLiteralString(text) : NodeFactory.createLiteralLang(text, language);
  }

  private static Node decimal(BigDecimal n) {
    return NodeFactory.createLiteralDT(JsonEncoder.decimal(n), XSDDatatype.XSDdecimal);
  }

  private static Node integer(int n) {
    return NodeFactory.createLiteralDT(Integer.toString(n), XSDDatatype.XSDinteger);
  }
}

package org.pddls.jena.rdf.internal;

import static org.pddls.jena.json.internal.Keys.*;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import java.util.function.Function;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.Property;
import org.apache.jena.rdf.model.RDFNode;
import org.apache.jena.rdf.model.Resource;
import org.apache.jena.rdf.model.Statement;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.*;
import org.pddls.jena.json.internal.Keys;
import org.pddls.jena.json.internal.Tokens;
import org.pddls.jena.json.internal.Vocabulary;

/**
 * RDF graph to model: a direct walk over the vocabulary, from the one node typed {@code pddl:Domain} or
 * {@code pddl:Problem}. Constructs are the blank nodes the JSON-LD gave each object, kinds their
 * {@code rdf:type}, ordered parts RDF lists, numbers {@code xsd:decimal} literals, and symbols IRI nodes
 * whose {@code pddl:name} is the PDDL name. Every error of the pass goes to the handler (RDF has no
 * positions to give); the caller throws at the end.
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
    return Kind.DOMAIN.equals(n.kind()) ? domain(n) : problem(n);
  }

  private Domain domain(RdfNode n) {
    Domain.Builder b = Domain.builder(Objects.requireNonNullElse(n.symbol(p(DOMAIN), true), ""));
    b.span(span);
    b.requirements(strings(n, REQUIREMENTS, Tokens.Kind.REQUIREMENT));
    b.context(context(n));
    b.types(list(n, TYPES, v -> typed(v, "a type declaration", TYPE_NAME, SUPERTYPE)));
    b.constants(list(n, CONSTANTS, v -> typed(v, "a constant declaration", OBJECT, OF_TYPE)));
    b.predicates(list(n, PREDICATES, this::predicate));
    b.functions(list(n, FUNCTIONS, this::function));
    b.constraints(optional(n, CONSTRAINTS, this::formula));
    b.structures(list(n, STRUCTURE, this::structure));
    return b.build();
  }

  private Problem problem(RdfNode n) {
    Problem.Builder b =
        Problem.builder(
            Objects.requireNonNullElse(n.symbol(p(PROBLEM), true), ""),
            Objects.requireNonNullElse(n.symbol(p(DOMAIN), true), ""));
    b.span(span);
    b.requirements(strings(n, REQUIREMENTS, Tokens.Kind.REQUIREMENT));
    b.context(context(n));
    b.objects(list(n, OBJECTS, v -> typed(v, "an object declaration", OBJECT, OF_TYPE)));
    b.init(list(n, INIT, this::init));
    b.goal(optional(n, GOAL, this::formula));
    b.constraints(optional(n, CONSTRAINTS, this::formula));
    b.metric(optional(n, METRIC, this::metric));
    b.length(optional(n, LENGTH, this::length));
    return b.build();
  }

  // ---- context and declarations

  private Context context(RdfNode doc) {
    if (!doc.has(p(PDDLS_CONTEXT))) {
      return null;
    }
    List<ContextEntry> entries =
        list(doc, PDDLS_CONTEXT, v -> {
          RdfNode n = node(v, "a context entry");
          if (n == null) {
            return null;
          }
          if (Kind.CONTEXT_REFERENCE.equals(n.kind())) {
            IriRef iri = iri(n, DOCUMENT);
            return iri == null ? null : new ContextReference(iri, span);
          }
          String term = n.token(p(TERM), TERM, true, Tokens.Kind.TERM);
          IriRef iri = iri(n, IRI);
          return term == null || iri == null ? null : new TermMapping(term, iri, span);
        });
    return new Context(entries, span);
  }

  private IriRef iri(RdfNode n, String key) {
    String text = n.token(p(key), key, true, Tokens.Kind.IRI);
    String form = n.string(p(FORM), false);
    IriRef.Form f = IriRef.Form.BARE;
    if (form != null) {
      try {
        f = IriRef.Form.valueOf(form.toUpperCase(Locale.ROOT));
      } catch (IllegalArgumentException e) {
        error("rdf-bad-value", "unknown IRI form \"" + form + "\"", "use \"angle\" or \"quoted\", or none for bare");
      }
    }
    return text == null ? null : new IriRef(text, f, span);
  }

  private TypedName typed(RDFNode v, String what, String nameKey, String typeKey) {
    RdfNode n = node(v, what);
    if (n == null) {
      return null;
    }
    String name = nameKey.equals(VARIABLE) ? n.token(p(nameKey), nameKey, true, Tokens.Kind.VARIABLE) : n.symbol(p(nameKey), true);
    Type type = optional(n, typeKey, this::type);
    return name == null ? null : new TypedName(name, type, span);
  }

  private TypedName parameter(RDFNode v) {
    return typed(v, "a parameter", VARIABLE, OF_TYPE);
  }

  private Type type(RDFNode v) {
    if (v.isURIResource()) {
      String name = symbolName(v);
      return name == null ? null : new Type.Primitive(name);
    }
    RdfNode n = node(v, "an either type");
    if (n == null) {
      return null;
    }
    List<String> members = list(n, EITHER, this::symbolName);
    return new Type.Either(members);
  }

  private PredicateDeclaration predicate(RDFNode v) {
    RdfNode n = node(v, "a predicate declaration");
    if (n == null) {
      return null;
    }
    String name = n.symbol(p(PREDICATE), true);
    List<TypedName> params = list(n, PARAMETERS, this::parameter);
    return name == null ? null : new PredicateDeclaration(name, params, span);
  }

  private FunctionDeclaration function(RDFNode v) {
    RdfNode n = node(v, "a function declaration");
    if (n == null) {
      return null;
    }
    String name = n.symbol(p(FUNCTION), true);
    List<TypedName> params = list(n, PARAMETERS, this::parameter);
    Type type = optional(n, OF_TYPE, this::type);
    return name == null ? null : new FunctionDeclaration(name, params, type, span);
  }

  private Structure structure(RDFNode v) {
    RdfNode n = node(v, "a structure");
    if (n == null) {
      return null;
    }
    String kind = kind(n);
    if (Kind.ACTION.equals(kind)) {
      String name = n.symbol(p(ACTION), true);
      List<TypedName> params = list(n, PARAMETERS, this::parameter);
      Formula pre = optional(n, PRECONDITION, this::formula);
      Effect eff = optional(n, EFFECT, this::effect);
      return name == null ? null : new Action(name, params, pre, eff, span);
    }
    if (Kind.DURATIVE_ACTION.equals(kind)) {
      String name = n.symbol(p(ACTION), true);
      List<TypedName> params = list(n, PARAMETERS, this::parameter);
      Formula duration = optional(n, DURATION, this::formula);
      Formula condition = optional(n, CONDITION, this::formula);
      Effect eff = optional(n, EFFECT, this::effect);
      return name == null ? null : new DurativeAction(name, params, duration, condition, eff, span);
    }
    if (Kind.DERIVED_PREDICATE.equals(kind)) {
      String name = n.symbol(p(PREDICATE), true);
      List<TypedName> params = list(n, PARAMETERS, this::parameter);
      Formula body = optional(n, BODY, this::formula);
      return name == null ? null : new DerivedPredicate(name, params, body, span);
    }
    unknown(kind, "a structure");
    return null;
  }

  // ---- formulas

  private Formula formula(RDFNode v) {
    RdfNode n = node(v, "a formula");
    if (n == null) {
      return null;
    }
    String kind = kind(n);
    if (kind == null) {
      return null;
    }
    switch (kind) {
      case Kind.ATOM:
        return atom(n);
      case Kind.NOT:
        return new Not(optional(n, OPERAND, this::formula), span);
      case Kind.AND:
        return new And(list(n, OPERANDS, this::formula), span);
      case Kind.OR:
        return new Or(list(n, OPERANDS, this::formula), span);
      case Kind.IMPLY:
        return new Imply(optional(n, ANTECEDENT, this::formula), optional(n, CONSEQUENT, this::formula), span);
      case Kind.EXISTS:
      case Kind.FORALL:
        return new Quantified(kind.equals(Kind.EXISTS) ? Quantifier.EXISTS : Quantifier.FORALL,
            list(n, VARIABLES, this::parameter), optional(n, BODY, this::formula), span);
      case Kind.COMPARISON:
        return new Comparison(n.token(p(OPERATOR), OPERATOR, true, Tokens.Kind.OPERATOR), optional(n, LEFT, this::expression),
            optional(n, RIGHT, this::expression), span);
      case Kind.PREFERENCE:
        return new Preference(n.token(p(PREFERENCE), PREFERENCE, false, Tokens.Kind.NAME), optional(n, BODY, this::formula), span);
      case Kind.TIMED:
        return new Timed(when(n), optional(n, BODY, this::formula), span);
      case Kind.MODAL:
        return new Modal(n.token(p(OPERATOR), OPERATOR, true, Tokens.Kind.OPERATOR), list(n, NUMBERS, this::decimal), list(n, OPERANDS, this::formula),
            span);
      default:
        unknown(kind, "a formula");
        return null;
    }
  }

  private Atom atom(RdfNode n) {
    String predicate = n.symbol(p(PREDICATE), true);
    return new Atom(Objects.requireNonNullElse(predicate, ""), list(n, ARGUMENTS, this::term), span);
  }

  private Atom atom(RDFNode v) {
    RdfNode n = node(v, "an atom");
    return n == null ? null : atom(n);
  }

  private TimeSpecifier when(RdfNode n) {
    String w = n.string(p(WHEN), true);
    for (TimeSpecifier t : TimeSpecifier.values()) {
      if (t.keyword().equals(w)) {
        return t;
      }
    }
    if (w != null) {
      error("rdf-bad-value", "unknown time specifier \"" + w + "\"", "use \"at start\", \"at end\" or \"over all\"");
    }
    return null;
  }

  // ---- effects

  private Effect effect(RDFNode v) {
    RdfNode n = node(v, "an effect");
    if (n == null) {
      return null;
    }
    String kind = kind(n);
    if (kind == null) {
      return null;
    }
    switch (kind) {
      case Kind.ATOM:
        return atom(n);
      case Kind.DELETE:
        return new Delete(optional(n, ATOM, this::atom), span);
      case Kind.AND_EFFECT:
        return new AndEffect(list(n, EFFECTS, this::effect), span);
      case Kind.FORALL_EFFECT:
        return new ForallEffect(list(n, VARIABLES, this::parameter), optional(n, EFFECT, this::effect), span);
      case Kind.WHEN:
        return new WhenEffect(optional(n, CONDITION, this::formula), optional(n, EFFECT, this::effect), span);
      case Kind.TIMED_EFFECT:
        return new TimedEffect(when(n), optional(n, EFFECT, this::effect), span);
      default:
        String op = kind.equals(Kind.FLUENT_UPDATE)
            ? n.token(p(OPERATOR), OPERATOR, true, Tokens.Kind.OPERATOR)
            : Vocabulary.updateOperatorOf(kind).orElse(null);
        if (op == null && !kind.equals(Kind.FLUENT_UPDATE)) {
          unknown(kind, "an effect");
          return null;
        }
        return new FluentUpdate(op, functionTerm(n, TARGET), optional(n, FLUENT_VALUE, this::expression), span);
    }
  }

  // ---- terms and expressions

  private Term term(RDFNode v) {
    Expression x = expression(v);
    if (x == null || x instanceof Term) {
      return (Term) x;
    }
    error("rdf-wrong-shape", "an argument is a number", "arguments are objects, variables or function terms");
    return null;
  }

  private FunctionTerm functionTerm(RdfNode n, String key) {
    Expression x = optional(n, key, this::expression);
    if (x == null || x instanceof FunctionTerm) {
      return (FunctionTerm) x;
    }
    error("rdf-wrong-shape", "the " + key + " of an update must be a pddl:FunctionTerm", "");
    return null;
  }

  private NumericExpression numeric(RDFNode v) {
    Expression x = expression(v);
    if (x == null || x instanceof NumericExpression) {
      return (NumericExpression) x;
    }
    error("rdf-wrong-shape", "an arithmetic operand is an object or variable", "use a numeric expression");
    return null;
  }

  private Expression expression(RDFNode v) {
    if (v.isLiteral()) {
      BigDecimal d = decimal(v);
      return d == null ? null : new NumberLiteral(d, span);
    }
    if (v.isURIResource()) {
      String name = symbolName(v);
      return name == null ? null : new ObjectName(name, span);
    }
    RdfNode n = node(v, "a term or expression");
    String kind = kind(n);
    if (kind == null) {
      return null;
    }
    switch (kind) {
      case Kind.VARIABLE:
        String name = n.token(p(VARIABLE), VARIABLE, true, Tokens.Kind.VARIABLE);
        return name == null ? null : new Variable(name, span);
      case Kind.FUNCTION_TERM:
        String f = n.symbol(p(FUNCTION), true);
        List<Term> args = list(n, ARGUMENTS, this::term);
        return f == null ? null : new FunctionTerm(f, args, span);
      case Kind.ARITHMETIC:
        return new Arithmetic(n.token(p(OPERATOR), OPERATOR, true, Tokens.Kind.OPERATOR), list(n, OPERANDS, this::numeric), span);
      case Kind.IS_VIOLATED:
        return new IsViolated(n.token(p(PREFERENCE), PREFERENCE, true, Tokens.Kind.NAME), span);
      default:
        SpecialValue.Kind special = Vocabulary.specialOf(kind).orElse(null);
        if (special != null) {
          return new SpecialValue(special, span);
        }
        unknown(kind, "a term or expression");
        return null;
    }
  }

  // ---- problems

  private InitElement init(RDFNode v) {
    RdfNode n = node(v, "an initial state element");
    if (n == null) {
      return null;
    }
    String kind = kind(n);
    if (Kind.ATOM.equals(kind)) {
      return atom(n);
    }
    if (Kind.NOT.equals(kind)) {
      return new Not(optional(n, OPERAND, this::formula), span);
    }
    if (Kind.FLUENT_ASSIGNMENT.equals(kind)) {
      return new FluentAssignment(functionTerm(n, TARGET), optional(n, FLUENT_VALUE, this::expression), span);
    }
    if (Kind.TIMED_LITERAL.equals(kind)) {
      return new TimedLiteral(optional(n, TIME, this::decimal), optional(n, LITERAL, this::init), span);
    }
    unknown(kind, "an initial state element");
    return null;
  }

  private Metric metric(RDFNode v) {
    RdfNode n = node(v, "a metric");
    if (n == null) {
      return null;
    }
    String o = n.string(p(OPTIMIZATION), true);
    Optimization opt = null;
    for (Optimization c : Optimization.values()) {
      if (c.keyword().equals(o)) {
        opt = c;
      }
    }
    if (o != null && opt == null) {
      error("rdf-bad-value", "unknown optimization \"" + o + "\"", "use minimize or maximize");
    }
    return new Metric(opt, optional(n, EXPRESSION, this::numeric), span);
  }

  private Length length(RDFNode v) {
    RdfNode n = node(v, "a length");
    return n == null ? null : new Length(integer(n, SERIAL), integer(n, PARALLEL), span);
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

  private BigDecimal decimal(RDFNode v) {
    if (v.isLiteral()) {
      try {
        return new BigDecimal(v.asLiteral().getLexicalForm());
      } catch (NumberFormatException e) {
        // reported below
      }
    }
    error("rdf-wrong-shape", "expected a decimal literal, found " + v, "write e.g. \"1.5\"^^xsd:decimal");
    return null;
  }

  private Integer integer(RdfNode n, String key) {
    RDFNode v = n.get(p(key));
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
    error("rdf-wrong-shape", "the " + key + " must be an integer, found " + v, "");
    return null;
  }

  private List<String> strings(RdfNode n, String key, Tokens.Kind kind) {
    List<String> out = new ArrayList<>();
    for (RDFNode v : n.list(p(key))) {
      if (v.isLiteral()) {
        String s = checked(v.asLiteral().getLexicalForm(), n.resource, key, kind);
        if (s != null) {
          out.add(s);
        }
      } else {
        error("rdf-wrong-shape", "the items of " + key + " must be literals", "");
      }
    }
    return out;
  }

  private <T> List<T> list(RdfNode n, String key, Function<RDFNode, T> item) {
    List<T> out = new ArrayList<>();
    for (RDFNode v : n.list(p(key))) {
      T t = item.apply(v);
      if (t != null) {
        out.add(t);
      }
    }
    return out;
  }

  private <T> T optional(RdfNode n, String key, Function<RDFNode, T> item) {
    RDFNode v = n.get(p(key));
    return v == null ? null : item.apply(v);
  }

  private RdfNode node(RDFNode v, String what) {
    if (v.isResource()) {
      return new RdfNode(this, v.asResource(), what);
    }
    error("rdf-wrong-shape", "expected " + what + ", found the literal " + v, "");
    return null;
  }

  private String kind(RdfNode n) {
    String k = n.kind();
    if (k == null) {
      error("rdf-no-kind", "a node " + n.resource + " has no rdf:type of the PDDL vocabulary",
          "type it, e.g. a pddl:Atom");
    }
    return k;
  }

  private void unknown(String kind, String what) {
    if (kind != null) {
      error("rdf-unknown-kind", kind + " is not " + what, "see ontologies/pddl.ttl");
    }
  }

  private static Property p(String key) {
    return Terms.p(key);
  }

}

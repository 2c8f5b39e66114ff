package org.pddls.jena.json.internal;

import static org.pddls.jena.json.internal.Keys.*;

import jakarta.json.JsonNumber;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.function.Function;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.*;

/**
 * PDDL-JSON to model, the inverse of {@link JsonEncoder}. Strict: an unknown key, a missing required key, a
 * value of the wrong shape or an unknown {@code @type} is an error at the value's line and column; decoding
 * goes on to find every error of the document (a bad part is left out), and the caller throws at the end.
 * The JSON-LD additions ({@code @context} and the two symbol tables) are accepted and ignored, so a
 * PDDL-JSON-LD file decodes as well.
 */
public final class JsonDecoder {
  private final DecodeContext cx;

  private JsonDecoder(DecodeContext cx) {
    this.cx = cx;
  }

  /** Returns the document, or null if it is too broken to build one; errors went to the handler. */
  public static PddlDocument decode(LocatedJson.Result json, String source, ErrorHandler handler) {
    return new JsonDecoder(new DecodeContext(handler, json.spans(), source)).document(json.root());
  }

  public static PddlDocument decode(JsonValue root, String source, ErrorHandler handler) {
    return new JsonDecoder(new DecodeContext(handler, Map.of(), source)).document(root);
  }

  private PddlDocument document(JsonValue root) {
    cx.root(root);
    JsonNode n = node(root, "a PDDL-JSON document");
    if (n == null) {
      return null;
    }
    n.ignore(CONTEXT);
    n.ignore(INSTANCE_SYMBOLS);
    n.ignore(VOCABULARY_SYMBOLS);
    String kind = n.string(TYPE, false);
    if (kind == null) {
      kind = n.has(PROBLEM) ? Kind.PROBLEM : Kind.DOMAIN;
    }
    PddlDocument d;
    if (kind.equals(Kind.DOMAIN)) {
      d = domain(n);
    } else if (kind.equals(Kind.PROBLEM)) {
      d = problem(n);
    } else {
      cx.error(n.span(), "json-unknown-kind", "a document must be a pddl:Domain or a pddl:Problem, not " + kind,
          "set \"@type\" to \"pddl:Domain\" or \"pddl:Problem\"");
      return null;
    }
    n.finish();
    return d;
  }

  private Domain domain(JsonNode n) {
    Domain.Builder b = Domain.builder(Objects.requireNonNullElse(n.token(DOMAIN, true, Tokens.Kind.NAME), ""));
    b.span(n.span());
    b.requirements(strings(n, REQUIREMENTS, Tokens.Kind.REQUIREMENT));
    b.context(context(n));
    b.types(list(n, TYPES, v -> typed(v, Kind.TYPE, TYPE_NAME, SUPERTYPE)));
    b.constants(list(n, CONSTANTS, v -> typed(v, Kind.CONSTANT, OBJECT, OF_TYPE)));
    b.predicates(list(n, PREDICATES, this::predicate));
    b.functions(list(n, FUNCTIONS, this::function));
    b.constraints(optional(n, CONSTRAINTS, this::formula));
    b.structures(list(n, STRUCTURE, this::structure));
    return b.build();
  }

  private Problem problem(JsonNode n) {
    Problem.Builder b =
        Problem.builder(
            Objects.requireNonNullElse(n.token(PROBLEM, true, Tokens.Kind.NAME), ""),
            Objects.requireNonNullElse(n.token(DOMAIN, true, Tokens.Kind.NAME), ""));
    b.span(n.span());
    b.requirements(strings(n, REQUIREMENTS, Tokens.Kind.REQUIREMENT));
    b.context(context(n));
    b.objects(list(n, OBJECTS, v -> typed(v, Kind.OBJECT, OBJECT, OF_TYPE)));
    b.init(list(n, INIT, this::init));
    b.goal(optional(n, GOAL, this::formula));
    b.constraints(optional(n, CONSTRAINTS, this::formula));
    b.metric(optional(n, METRIC, this::metric));
    b.length(optional(n, LENGTH, this::length));
    return b.build();
  }

  // ---- context and declarations

  private Context context(JsonNode doc) {
    if (doc.get(PDDLS_CONTEXT) == null) {
      return null;
    }
    List<ContextEntry> entries =
        list(
            doc,
            PDDLS_CONTEXT,
            v -> {
              JsonNode n = node(v, "a context entry");
              if (n == null) {
                return null;
              }
              String kind = n.string(TYPE, false);
              ContextEntry e;
              if (Kind.CONTEXT_REFERENCE.equals(kind) || (kind == null && n.has(DOCUMENT))) {
                IriRef iri = iri(n, DOCUMENT);
                e = iri == null ? null : new ContextReference(iri, n.span());
              } else if (kind == null || kind.equals(Kind.TERM_MAPPING)) {
                String term = n.token(TERM, true, Tokens.Kind.TERM);
                IriRef iri = iri(n, IRI);
                e = term == null || iri == null ? null : new TermMapping(term, iri, n.span());
              } else {
                unknownKind(n, kind, "a context entry", "pddls:TermMapping or pddls:ContextReference");
                e = null;
              }
              n.finish();
              return e;
            });
    return new Context(entries, doc.span());
  }

  private IriRef iri(JsonNode n, String key) {
    String text = n.token(key, true, Tokens.Kind.IRI);
    String form = n.string(FORM, false);
    IriRef.Form f = IriRef.Form.BARE;
    if (form != null) {
      try {
        f = IriRef.Form.valueOf(form.toUpperCase(Locale.ROOT));
      } catch (IllegalArgumentException e) {
        cx.error(n.span(), "json-bad-value", "\"" + FORM + "\" must be \"bare\", \"angle\" or \"quoted\", not \"" + form + "\"",
            "leave it out for a bare IRI");
      }
    }
    return text == null ? null : new IriRef(text, f, n.span());
  }

  private TypedName typed(JsonValue v, String kind, String nameKey, String typeKey) {
    JsonNode n = node(v, "a " + kind + " declaration");
    if (n == null) {
      return null;
    }
    optionalKind(n, kind);
    String name = n.token(nameKey, true, nameKey.equals(VARIABLE) ? Tokens.Kind.VARIABLE : Tokens.Kind.NAME);
    Type type = optional(n, typeKey, this::type);
    n.finish();
    return name == null ? null : new TypedName(name, type, n.span());
  }

  private TypedName parameter(JsonValue v) {
    return typed(v, Kind.PARAMETER, VARIABLE, OF_TYPE);
  }

  private Type type(JsonValue v) {
    if (v instanceof JsonString s) {
      String name = cx.checked(s.getString(), v, cx.span(v), Tokens.Kind.NAME);
      return name == null ? null : new Type.Primitive(name);
    }
    JsonNode n = node(v, "a type (a string, or a pddl:Either)");
    if (n == null) {
      return null;
    }
    optionalKind(n, Kind.EITHER);
    List<String> members = strings(n, EITHER, Tokens.Kind.NAME);
    n.finish();
    return new Type.Either(members);
  }

  private PredicateDeclaration predicate(JsonValue v) {
    JsonNode n = node(v, "a predicate declaration");
    if (n == null) {
      return null;
    }
    optionalKind(n, Kind.PREDICATE);
    String name = n.token(PREDICATE, true, Tokens.Kind.NAME);
    List<TypedName> params = list(n, PARAMETERS, this::parameter);
    n.finish();
    return name == null ? null : new PredicateDeclaration(name, params, n.span());
  }

  private FunctionDeclaration function(JsonValue v) {
    JsonNode n = node(v, "a function declaration");
    if (n == null) {
      return null;
    }
    optionalKind(n, Kind.FUNCTION);
    String name = n.token(FUNCTION, true, Tokens.Kind.NAME);
    List<TypedName> params = list(n, PARAMETERS, this::parameter);
    Type type = optional(n, OF_TYPE, this::type);
    n.finish();
    return name == null ? null : new FunctionDeclaration(name, params, type, n.span());
  }

  private Structure structure(JsonValue v) {
    JsonNode n = node(v, "a structure");
    if (n == null) {
      return null;
    }
    String kind = requiredKind(n);
    Structure s = null;
    if (Kind.ACTION.equals(kind)) {
      String name = n.token(ACTION, true, Tokens.Kind.NAME);
      List<TypedName> params = list(n, PARAMETERS, this::parameter);
      Formula pre = optional(n, PRECONDITION, this::formula);
      Effect eff = optional(n, EFFECT, this::effect);
      s = name == null ? null : new Action(name, params, pre, eff, n.span());
    } else if (Kind.DURATIVE_ACTION.equals(kind)) {
      String name = n.token(ACTION, true, Tokens.Kind.NAME);
      List<TypedName> params = list(n, PARAMETERS, this::parameter);
      Formula duration = optional(n, DURATION, this::formula);
      Formula condition = optional(n, CONDITION, this::formula);
      Effect eff = optional(n, EFFECT, this::effect);
      s = name == null ? null : new DurativeAction(name, params, duration, condition, eff, n.span());
    } else if (Kind.DERIVED_PREDICATE.equals(kind)) {
      String name = n.token(PREDICATE, true, Tokens.Kind.NAME);
      List<TypedName> params = list(n, PARAMETERS, this::parameter);
      Formula body = optional(n, BODY, this::formula);
      s = name == null ? null : new DerivedPredicate(name, params, body, n.span());
    } else if (kind != null) {
      unknownKind(n, kind, "a structure", "pddl:Action, pddl:DurativeAction or pddl:DerivedPredicate");
    }
    n.finish();
    return s;
  }

  // ---- formulas

  private Formula formula(JsonValue v) {
    JsonNode n = node(v, "a formula");
    if (n == null) {
      return null;
    }
    String kind = requiredKind(n);
    Formula f = kind == null ? null : formula(n, kind);
    n.finish();
    return f;
  }

  private Formula formula(JsonNode n, String kind) {
    return switch (kind) {
      case Kind.ATOM -> atom(n);
      case Kind.NOT -> new Not(optional(n, OPERAND, this::formula), n.span());
      case Kind.AND -> new And(list(n, OPERANDS, this::formula), n.span());
      case Kind.OR -> new Or(list(n, OPERANDS, this::formula), n.span());
      case Kind.IMPLY ->
          new Imply(optional(n, ANTECEDENT, this::formula), optional(n, CONSEQUENT, this::formula), n.span());
      case Kind.EXISTS, Kind.FORALL ->
          new Quantified(
              kind.equals(Kind.EXISTS) ? Quantifier.EXISTS : Quantifier.FORALL,
              list(n, VARIABLES, this::parameter),
              optional(n, BODY, this::formula),
              n.span());
      case Kind.COMPARISON ->
          new Comparison(
              n.token(OPERATOR, true, Tokens.Kind.OPERATOR), optional(n, LEFT, this::expression), optional(n, RIGHT, this::expression),
              n.span());
      case Kind.PREFERENCE -> new Preference(n.token(PREFERENCE, false, Tokens.Kind.NAME), optional(n, BODY, this::formula), n.span());
      case Kind.TIMED -> new Timed(when(n), optional(n, BODY, this::formula), n.span());
      case Kind.MODAL ->
          new Modal(
              n.token(OPERATOR, true, Tokens.Kind.OPERATOR),
              list(n, NUMBERS, v -> decimal(v, NUMBERS)),
              list(n, OPERANDS, this::formula),
              n.span());
      default -> {
        unknownKind(n, kind, "a formula", "pddl:Atom, pddl:And, pddl:Or, pddl:Not, pddl:Imply, pddl:Exists, "
            + "pddl:Forall, pddl:Comparison, pddl:Preference, pddl:Timed or pddl:Modal");
        yield null;
      }
    };
  }

  private Atom atom(JsonNode n) {
    String predicate = n.token(PREDICATE, true, Tokens.Kind.NAME);
    List<Term> args = list(n, ARGUMENTS, this::term);
    return new Atom(Objects.requireNonNullElse(predicate, ""), args, n.span());
  }

  private Atom atom(JsonValue v) {
    JsonNode n = node(v, "an atom");
    if (n == null) {
      return null;
    }
    optionalKind(n, Kind.ATOM);
    Atom a = atom(n);
    n.finish();
    return a;
  }

  private TimeSpecifier when(JsonNode n) {
    String w = n.string(WHEN, true);
    for (TimeSpecifier t : TimeSpecifier.values()) {
      if (t.keyword().equals(w)) {
        return t;
      }
    }
    if (w != null) {
      cx.error(n.span(), "json-bad-value", "\"" + WHEN + "\" must be \"at start\", \"at end\" or \"over all\", not \""
          + w + "\"", "use one of the three PDDL time specifiers");
    }
    return null;
  }

  // ---- effects

  private Effect effect(JsonValue v) {
    JsonNode n = node(v, "an effect");
    if (n == null) {
      return null;
    }
    String kind = requiredKind(n);
    Effect e = kind == null ? null : effect(n, kind);
    n.finish();
    return e;
  }

  private Effect effect(JsonNode n, String kind) {
    switch (kind) {
      case Kind.ATOM:
        return atom(n);
      case Kind.DELETE:
        return new Delete(optional(n, ATOM, this::atom), n.span());
      case Kind.AND_EFFECT:
        return new AndEffect(list(n, EFFECTS, this::effect), n.span());
      case Kind.FORALL_EFFECT:
        return new ForallEffect(list(n, VARIABLES, this::parameter), optional(n, EFFECT, this::effect), n.span());
      case Kind.WHEN:
        return new WhenEffect(optional(n, CONDITION, this::formula), optional(n, EFFECT, this::effect), n.span());
      case Kind.TIMED_EFFECT:
        return new TimedEffect(when(n), optional(n, EFFECT, this::effect), n.span());
      default:
        String operator =
            kind.equals(Kind.FLUENT_UPDATE) ? n.token(OPERATOR, true, Tokens.Kind.OPERATOR) : Vocabulary.updateOperatorOf(kind).orElse(null);
        if (operator == null && !kind.equals(Kind.FLUENT_UPDATE)) {
          unknownKind(n, kind, "an effect", "pddl:Atom, pddl:Delete, pddl:AndEffect, pddl:ForallEffect, pddl:When, "
              + "pddl:Assign, pddl:Increase, pddl:Decrease, pddl:ScaleUp, pddl:ScaleDown or pddl:TimedEffect");
          return null;
        }
        return new FluentUpdate(operator, functionTerm(n, TARGET), optional(n, FLUENT_VALUE, this::expression), n.span());
    }
  }

  // ---- terms and expressions

  private Term term(JsonValue v) {
    Expression x = expression(v);
    if (x == null || x instanceof Term) {
      return (Term) x;
    }
    cx.error(cx.span(v), "json-wrong-shape", "an argument must be an object name, a pddl:Variable or a "
        + "pddl:FunctionTerm", "write numbers only where a numeric expression is expected");
    return null;
  }

  private FunctionTerm functionTerm(JsonNode n, String key) {
    Expression x = optional(n, key, this::expression);
    if (x == null || x instanceof FunctionTerm) {
      return (FunctionTerm) x;
    }
    cx.error(n.span(), "json-wrong-shape", "\"" + key + "\" must be a pddl:FunctionTerm", "write {\"@type\": "
        + "\"pddl:FunctionTerm\", \"pddl:function\": ...}");
    return null;
  }

  private Expression expression(JsonValue v) {
    if (v instanceof JsonString s) {
      String name = cx.checked(s.getString(), v, cx.span(v), Tokens.Kind.NAME);
      return name == null ? null : new ObjectName(name, cx.span(v));
    }
    JsonNode n = node(v, "a term or expression");
    if (n == null) {
      return null;
    }
    Expression x;
    if (n.has(VALUE)) {
      optionalKind(n, Kind.DECIMAL);
      BigDecimal d = decimal(n.get(VALUE), VALUE);
      x = d == null ? null : new NumberLiteral(d, n.span());
    } else {
      String kind = requiredKind(n);
      x = kind == null ? null : expression(n, kind);
    }
    n.finish();
    return x;
  }

  private Expression expression(JsonNode n, String kind) {
    switch (kind) {
      case Kind.VARIABLE:
        String name = n.token(VARIABLE, true, Tokens.Kind.VARIABLE);
        return name == null ? null : new Variable(name, n.span());
      case Kind.FUNCTION_TERM:
        String f = n.token(FUNCTION, true, Tokens.Kind.NAME);
        List<Term> args = list(n, ARGUMENTS, this::term);
        return f == null ? null : new FunctionTerm(f, args, n.span());
      case Kind.ARITHMETIC:
        return new Arithmetic(n.token(OPERATOR, true, Tokens.Kind.OPERATOR), list(n, OPERANDS, this::numeric), n.span());
      case Kind.IS_VIOLATED:
        return new IsViolated(n.token(PREFERENCE, true, Tokens.Kind.NAME), n.span());
      default:
        SpecialValue.Kind special = Vocabulary.specialOf(kind).orElse(null);
        if (special != null) {
          return new SpecialValue(special, n.span());
        }
        unknownKind(n, kind, "a term or expression", "pddl:Variable, pddl:FunctionTerm, pddl:Arithmetic, "
            + "pddl:IsViolated, pddl:TotalTime, pddl:Duration, pddl:ContinuousTime, pddl:Undefined, or a "
            + "{\"@value\": \"1.5\", \"@type\": \"xsd:decimal\"} number");
        return null;
    }
  }

  private NumericExpression numeric(JsonValue v) {
    Expression x = expression(v);
    if (x == null || x instanceof NumericExpression) {
      return (NumericExpression) x;
    }
    cx.error(cx.span(v), "json-wrong-shape", "an arithmetic operand must be a numeric expression, not an "
        + "object or variable", "use a number, a function term or an arithmetic expression");
    return null;
  }

  // ---- problems

  private InitElement init(JsonValue v) {
    JsonNode n = node(v, "an initial state element");
    if (n == null) {
      return null;
    }
    String kind = requiredKind(n);
    InitElement e = null;
    if (Kind.ATOM.equals(kind)) {
      e = atom(n);
    } else if (Kind.NOT.equals(kind)) {
      e = new Not(optional(n, OPERAND, this::formula), n.span());
    } else if (Kind.FLUENT_ASSIGNMENT.equals(kind)) {
      e = new FluentAssignment(functionTerm(n, TARGET), optional(n, FLUENT_VALUE, this::expression), n.span());
    } else if (Kind.TIMED_LITERAL.equals(kind)) {
      BigDecimal time = decimal(n.get(TIME), TIME);
      e = new TimedLiteral(time, optional(n, LITERAL, this::init), n.span());
    } else if (kind != null) {
      unknownKind(n, kind, "an initial state element",
          "pddl:Atom, pddl:Not, pddl:FluentAssignment or pddl:TimedLiteral");
    }
    n.finish();
    return e;
  }

  private Metric metric(JsonValue v) {
    JsonNode n = node(v, "a metric");
    if (n == null) {
      return null;
    }
    optionalKind(n, Kind.METRIC);
    String o = n.string(OPTIMIZATION, true);
    Optimization opt = null;
    for (Optimization candidate : Optimization.values()) {
      if (candidate.keyword().equals(o)) {
        opt = candidate;
      }
    }
    if (o != null && opt == null) {
      cx.error(n.span(), "json-bad-value", "\"" + OPTIMIZATION + "\" must be \"minimize\" or \"maximize\"",
          "write one of the two");
    }
    Metric m = new Metric(opt, optional(n, EXPRESSION, this::numeric), n.span());
    n.finish();
    return m;
  }

  private Length length(JsonValue v) {
    JsonNode n = node(v, "a length");
    if (n == null) {
      return null;
    }
    optionalKind(n, Kind.LENGTH);
    Length l = new Length(integer(n, SERIAL), integer(n, PARALLEL), n.span());
    n.finish();
    return l;
  }

  // ---- scalars and helpers

  private Integer integer(JsonNode n, String key) {
    JsonValue v = n.get(key);
    if (v == null) {
      return null;
    }
    if (v instanceof JsonNumber num && num.isIntegral()) {
      try {
        return num.intValueExact();
      } catch (ArithmeticException e) {
        // reported below
      }
    }
    cx.error(cx.span(v, n.span()), "json-wrong-shape", "\"" + key + "\" must be an integer", "write e.g. 10");
    return null;
  }

  private BigDecimal decimal(JsonValue v, String key) {
    if (v instanceof JsonString s) {
      try {
        return new BigDecimal(s.getString());
      } catch (NumberFormatException e) {
        // reported below
      }
    }
    cx.error(cx.span(v), "json-wrong-shape", "\"" + key + "\" must be a decimal number written as a string",
        "write e.g. \"1.5\" (strings keep the digits exactly, through JSON-LD too)");
    return null;
  }

  private List<String> strings(JsonNode n, String key, Tokens.Kind kind) {
    List<String> out = new ArrayList<>();
    for (JsonValue v : n.array(key)) {
      if (v instanceof JsonString s) {
        String checked = cx.checked(s.getString(), v, n.span(), kind);
        if (checked != null) {
          out.add(checked);
        }
      } else {
        cx.error(cx.span(v, n.span()), "json-wrong-shape", "the items of \"" + key + "\" must be strings",
            "write JSON strings");
      }
    }
    return out;
  }

  private <T> List<T> list(JsonNode n, String key, Function<JsonValue, T> item) {
    List<T> out = new ArrayList<>();
    for (JsonValue v : n.array(key)) {
      T t = item.apply(v);
      if (t != null) {
        out.add(t);
      }
    }
    return out;
  }

  private <T> T optional(JsonNode n, String key, Function<JsonValue, T> item) {
    JsonValue v = n.get(key);
    return v == null ? null : item.apply(v);
  }

  private JsonNode node(JsonValue v, String what) {
    if (v instanceof JsonObject o) {
      return new JsonNode(cx, o);
    }
    cx.error(cx.span(v), "json-wrong-shape", "expected " + what + " (a JSON object), found " + describe(v),
        "see pddl-json.schema.json");
    return null;
  }

  private String requiredKind(JsonNode n) {
    String kind = n.string(TYPE, true);
    return kind;
  }

  private void optionalKind(JsonNode n, String expected) {
    String kind = n.string(TYPE, false);
    if (kind != null && !kind.equals(expected)) {
      cx.error(n.span(), "json-unknown-kind", "expected " + expected + " here, found " + kind,
          "write \"@type\": \"" + expected + "\" or leave it out");
    }
  }

  private void unknownKind(JsonNode n, String kind, String what, String expected) {
    cx.error(n.span(), "json-unknown-kind", "\"" + kind + "\" is not " + what, "expected " + expected);
  }

  private static String describe(JsonValue v) {
    if (v == null) {
      return "nothing";
    }
    return switch (v.getValueType()) {
      case ARRAY -> "an array";
      case STRING -> "a string";
      case NUMBER -> "a number";
      case TRUE, FALSE -> "a boolean";
      case NULL -> "null";
      case OBJECT -> "an object";
    };
  }
}

package org.pddls.jena.json.internal;

import static org.pddls.jena.json.internal.Keys.*;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonObjectBuilder;
import jakarta.json.JsonValue;
import java.math.BigDecimal;
import java.util.List;
import java.util.function.Function;
import org.pddls.core.model.*;
import org.pddls.jena.json.Jsons;

/**
 * Model to PDDL-JSON. Lists keep their order (they are {@code @list}s in the vocabulary context), optional
 * parts that are null are left out, empty lists are left out, names are JSON strings, and every formula,
 * effect and expression is an object whose {@code @type} says what it is. Stateless.
 */
public final class JsonEncoder {
  private JsonEncoder() {}

  public static JsonObject encode(PddlDocument document) {
    if (document instanceof Domain d) {
      return domain(d);
    } else if (document instanceof Problem p) {
      return problem(p);
    }
    throw new IllegalArgumentException("unknown construct: " + document);
  }

  private static JsonObject domain(Domain d) {
    JsonObjectBuilder b = kind(Kind.DOMAIN).add(DOMAIN, d.name());
    strings(b, REQUIREMENTS, d.requirements());
    context(b, d.context());
    list(b, TYPES, d.types(), t -> typed(Kind.TYPE, TYPE_NAME, SUPERTYPE, t));
    list(b, CONSTANTS, d.constants(), c -> typed(Kind.CONSTANT, OBJECT, OF_TYPE, c));
    list(b, PREDICATES, d.predicates(), JsonEncoder::predicate);
    list(b, FUNCTIONS, d.functions(), JsonEncoder::function);
    optional(b, CONSTRAINTS, d.constraints(), JsonEncoder::formula);
    list(b, STRUCTURE, d.structures(), JsonEncoder::structure);
    return b.build();
  }

  private static JsonObject problem(Problem p) {
    JsonObjectBuilder b = kind(Kind.PROBLEM).add(PROBLEM, p.name()).add(DOMAIN, p.domain());
    strings(b, REQUIREMENTS, p.requirements());
    context(b, p.context());
    list(b, OBJECTS, p.objects(), o -> typed(Kind.OBJECT, OBJECT, OF_TYPE, o));
    list(b, INIT, p.init(), JsonEncoder::init);
    optional(b, GOAL, p.goal(), JsonEncoder::formula);
    optional(b, CONSTRAINTS, p.constraints(), JsonEncoder::formula);
    optional(b, METRIC, p.metric(), JsonEncoder::metric);
    optional(b, LENGTH, p.length(), JsonEncoder::length);
    return b.build();
  }

  // ---- context, declarations, structures

  private static void context(JsonObjectBuilder b, Context context) {
    if (context == null) {
      return;
    }
    JsonArrayBuilder a = Jsons.PROVIDER.createArrayBuilder();
    for (ContextEntry e : context.entries()) {
      JsonObjectBuilder o;
      if (e instanceof TermMapping m) {
        o = iri(kind(Kind.TERM_MAPPING).add(TERM, m.term()), IRI, m.iri());
      } else if (e instanceof ContextReference r) {
        o = iri(kind(Kind.CONTEXT_REFERENCE), DOCUMENT, r.document());
      } else {
        throw new IllegalArgumentException("unknown entry: " + e);
      }
      a.add(o);
    }
    // Written even when empty: "(:context)" and no context at all are different documents.
    b.add(PDDLS_CONTEXT, a);
  }

  private static JsonObjectBuilder iri(JsonObjectBuilder o, String key, IriRef iri) {
    o.add(key, iri.text());
    if (iri.form() != IriRef.Form.BARE) {
      o.add(FORM, iri.form().name().toLowerCase(java.util.Locale.ROOT));
    }
    return o;
  }

  private static JsonObject typed(String kind, String nameKey, String typeKey, TypedName t) {
    JsonObjectBuilder b = kind(kind).add(nameKey, t.name());
    if (t.type() != null) {
      b.add(typeKey, type(t.type()));
    }
    return b.build();
  }

  private static JsonObject parameter(TypedName t) {
    return typed(Kind.PARAMETER, VARIABLE, OF_TYPE, t);
  }

  private static JsonValue type(Type t) {
    if (t instanceof Type.Primitive p) {
      return Jsons.PROVIDER.createValue(p.name());
    } else if (t instanceof Type.Either e) {
      return kind(Kind.EITHER).add(EITHER, Jsons.PROVIDER.createArrayBuilder(e.types())).build();
    }
    throw new IllegalArgumentException("unknown construct: " + t);
  }

  private static JsonObject predicate(PredicateDeclaration p) {
    JsonObjectBuilder b = kind(Kind.PREDICATE).add(PREDICATE, p.name());
    list(b, PARAMETERS, p.parameters(), JsonEncoder::parameter);
    return b.build();
  }

  private static JsonObject function(FunctionDeclaration f) {
    JsonObjectBuilder b = kind(Kind.FUNCTION).add(FUNCTION, f.name());
    list(b, PARAMETERS, f.parameters(), JsonEncoder::parameter);
    if (f.type() != null) {
      b.add(OF_TYPE, type(f.type()));
    }
    return b.build();
  }

  private static JsonObject structure(Structure s) {
    if (s instanceof Action a) {
      JsonObjectBuilder b = kind(Kind.ACTION).add(ACTION, a.name());
      list(b, PARAMETERS, a.parameters(), JsonEncoder::parameter);
      optional(b, PRECONDITION, a.precondition(), JsonEncoder::formula);
      optional(b, EFFECT, a.effect(), JsonEncoder::effect);
      return b.build();
    } else if (s instanceof DurativeAction a) {
      JsonObjectBuilder b = kind(Kind.DURATIVE_ACTION).add(ACTION, a.name());
      list(b, PARAMETERS, a.parameters(), JsonEncoder::parameter);
      optional(b, DURATION, a.duration(), JsonEncoder::formula);
      optional(b, CONDITION, a.condition(), JsonEncoder::formula);
      optional(b, EFFECT, a.effect(), JsonEncoder::effect);
      return b.build();
    } else if (s instanceof DerivedPredicate d) {
      JsonObjectBuilder b = kind(Kind.DERIVED_PREDICATE).add(PREDICATE, d.predicate());
      list(b, PARAMETERS, d.parameters(), JsonEncoder::parameter);
      optional(b, BODY, d.body(), JsonEncoder::formula);
      return b.build();
    }
    throw new IllegalArgumentException("unknown construct: " + s);
  }

  // ---- formulas

  static JsonObject formula(Formula f) {
    if (f instanceof Atom a) {
      return atom(a);
    } else if (f instanceof Not n) {
      return with(kind(Kind.NOT), OPERAND, n.operand(), JsonEncoder::formula).build();
    } else if (f instanceof And a) {
      return listed(Kind.AND, OPERANDS, a.operands(), JsonEncoder::formula);
    } else if (f instanceof Or o) {
      return listed(Kind.OR, OPERANDS, o.operands(), JsonEncoder::formula);
    } else if (f instanceof Imply i) {
      JsonObjectBuilder b = with(kind(Kind.IMPLY), ANTECEDENT, i.antecedent(), JsonEncoder::formula);
      return with(b, CONSEQUENT, i.consequent(), JsonEncoder::formula).build();
    } else if (f instanceof Quantified q) {
      String k = q.quantifier() == Quantifier.EXISTS ? Kind.EXISTS : Kind.FORALL;
      JsonObjectBuilder b = kind(k);
      b.add(VARIABLES, array(q.variables(), JsonEncoder::parameter));
      optional(b, BODY, q.body(), JsonEncoder::formula);
      return b.build();
    } else if (f instanceof Comparison c) {
      JsonObjectBuilder b = with(kind(Kind.COMPARISON).add(OPERATOR, c.operator()), LEFT, c.left(), JsonEncoder::expression);
      return with(b, RIGHT, c.right(), JsonEncoder::expression).build();
    } else if (f instanceof Preference p) {
      JsonObjectBuilder b = kind(Kind.PREFERENCE);
      if (p.name() != null) {
        b.add(PREFERENCE, p.name());
      }
      optional(b, BODY, p.body(), JsonEncoder::formula);
      return b.build();
    } else if (f instanceof Timed t) {
      return with(kind(Kind.TIMED).add(WHEN, t.when().keyword()), BODY, t.body(), JsonEncoder::formula).build();
    } else if (f instanceof Modal m) {
      JsonObjectBuilder b = kind(Kind.MODAL).add(OPERATOR, m.operator());
      if (!m.numbers().isEmpty()) {
        b.add(NUMBERS, array(m.numbers(), n -> Jsons.PROVIDER.createValue(decimal(n))));
      }
      b.add(OPERANDS, array(m.operands(), JsonEncoder::formula));
      return b.build();
    }
    throw new IllegalArgumentException("unknown construct: " + f);
  }

  private static JsonObject atom(Atom a) {
    JsonObjectBuilder b = kind(Kind.ATOM).add(PREDICATE, a.predicate());
    list(b, ARGUMENTS, a.arguments(), JsonEncoder::expression);
    return b.build();
  }

  // ---- effects

  static JsonObject effect(Effect e) {
    if (e instanceof Atom a) {
      return atom(a);
    } else if (e instanceof Delete d) {
      return with(kind(Kind.DELETE), ATOM, d.atom(), JsonEncoder::atom).build();
    } else if (e instanceof AndEffect a) {
      return listed(Kind.AND_EFFECT, EFFECTS, a.effects(), JsonEncoder::effect);
    } else if (e instanceof ForallEffect f) {
      return with(kind(Kind.FORALL_EFFECT).add(VARIABLES, array(f.variables(), JsonEncoder::parameter)), EFFECT, f.effect(),
                JsonEncoder::effect).build();
    } else if (e instanceof WhenEffect w) {
      return with(with(kind(Kind.WHEN), CONDITION, w.condition(), JsonEncoder::formula), EFFECT, w.effect(),
                JsonEncoder::effect).build();
    } else if (e instanceof FluentUpdate u) {
      String k = Vocabulary.UPDATE_KINDS.get(u.operator());
      JsonObjectBuilder b = kind(k == null ? Kind.FLUENT_UPDATE : k);
      if (k == null) {
        // An operator spelled otherwise than PDDL's keyword keeps its spelling.
        b.add(OPERATOR, u.operator());
      }
      return with(with(b, TARGET, u.target(), JsonEncoder::expression), FLUENT_VALUE, u.value(), JsonEncoder::expression).build();
    } else if (e instanceof TimedEffect t) {
      return with(kind(Kind.TIMED_EFFECT).add(WHEN, t.when().keyword()), EFFECT, t.effect(), JsonEncoder::effect).build();
    }
    throw new IllegalArgumentException("unknown construct: " + e);
  }

  // ---- terms and expressions: an object name is a plain string (a symbol), a number a typed value

  static JsonValue expression(Expression x) {
    if (x instanceof ObjectName o) {
      return Jsons.PROVIDER.createValue(o.name());
    } else if (x instanceof Variable v) {
      return kind(Kind.VARIABLE).add(VARIABLE, v.name()).build();
    } else if (x instanceof FunctionTerm f) {
      JsonObjectBuilder b = kind(Kind.FUNCTION_TERM).add(FUNCTION, f.function());
      list(b, ARGUMENTS, f.arguments(), JsonEncoder::expression);
      return b.build();
    } else if (x instanceof NumberLiteral n) {
      return Jsons.PROVIDER.createObjectBuilder().add(VALUE, decimal(n.value())).add(TYPE, Kind.DECIMAL).build();
    } else if (x instanceof Arithmetic a) {
      return kind(Kind.ARITHMETIC).add(OPERATOR, a.operator()).add(OPERANDS, array(a.operands(), JsonEncoder::expression))
            .build();
    } else if (x instanceof SpecialValue s) {
      return kind(Vocabulary.SPECIAL_KINDS.get(s.kind())).build();
    } else if (x instanceof IsViolated v) {
      return kind(Kind.IS_VIOLATED).add(PREFERENCE, v.preference()).build();
    }
    throw new IllegalArgumentException("unknown construct: " + x);
  }

  // ---- problems

  private static JsonObject init(InitElement e) {
    if (e instanceof Atom a) {
      return atom(a);
    } else if (e instanceof Not n) {
      return formula(n);
    } else if (e instanceof FluentAssignment f) {
      return with(with(kind(Kind.FLUENT_ASSIGNMENT), TARGET, f.function(), JsonEncoder::expression), FLUENT_VALUE, f.value(),
                JsonEncoder::expression).build();
    } else if (e instanceof TimedLiteral t) {
      return with(kind(Kind.TIMED_LITERAL).add(TIME, decimal(t.time())), LITERAL, t.literal(), JsonEncoder::init).build();
    }
    throw new IllegalArgumentException("unknown construct: " + e);
  }

  private static JsonObject metric(Metric m) {
    JsonObjectBuilder b = kind(Kind.METRIC).add(OPTIMIZATION, m.optimization().keyword());
    optional(b, EXPRESSION, m.expression(), JsonEncoder::expression);
    return b.build();
  }

  private static JsonObject length(Length l) {
    JsonObjectBuilder b = kind(Kind.LENGTH);
    if (l.serial() != null) {
      b.add(SERIAL, l.serial());
    }
    if (l.parallel() != null) {
      b.add(PARALLEL, l.parallel());
    }
    return b.build();
  }

  // ---- helpers

  /**
   * A decimal as text: JSON numbers would do for JSON, but JSON-LD turns {@code 1.0} into {@code 1} and
   * {@code 2.50} into {@code 2.5E0}, so numbers travel as {@code xsd:decimal} lexical forms, scale kept.
   */
  public static String decimal(BigDecimal n) {
    return n.scale() >= 0 ? n.toPlainString() : n.toString();
  }

  private static JsonObjectBuilder kind(String kind) {
    return Jsons.PROVIDER.createObjectBuilder().add(TYPE, kind);
  }

  private static <T> JsonObject listed(String kind, String key, List<T> items, Function<T, ? extends JsonValue> f) {
    return kind(kind).add(key, array(items, f)).build();
  }

  private static <T> JsonArrayBuilder array(List<T> items, Function<T, ? extends JsonValue> f) {
    JsonArrayBuilder a = Jsons.PROVIDER.createArrayBuilder();
    items.forEach(i -> a.add(f.apply(i)));
    return a;
  }

  private static <T> void list(JsonObjectBuilder b, String key, List<T> items, Function<T, ? extends JsonValue> f) {
    if (!items.isEmpty()) {
      b.add(key, array(items, f));
    }
  }

  private static void strings(JsonObjectBuilder b, String key, List<String> items) {
    if (!items.isEmpty()) {
      b.add(key, Jsons.PROVIDER.createArrayBuilder(items));
    }
  }

  /** Adds the value unless it is null: a record built in code may leave any part out, and so may JSON. */
  private static <T> JsonObjectBuilder with(JsonObjectBuilder b, String key, T value, Function<T, ? extends JsonValue> f) {
    if (value != null) {
      b.add(key, f.apply(value));
    }
    return b;
  }

  private static <T> void optional(JsonObjectBuilder b, String key, T value, Function<T, ? extends JsonValue> f) {
    if (value != null) {
      b.add(key, f.apply(value));
    }
  }
}

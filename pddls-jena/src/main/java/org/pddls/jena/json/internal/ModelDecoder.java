package org.pddls.jena.json.internal;

import static org.pddls.jena.json.internal.Keys.*;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.function.Function;
import org.pddls.core.model.*;
import org.pddls.jena.json.internal.DecodeNode.Misplaced;

/**
 * Document nodes to model, once for PDDL-JSON and RDF: each PDDL construct is read here from a
 * {@link DecodeNode}, which reports shape errors in its format's words and positions. Decoding goes on past
 * errors to find every error of the document (a bad part is left out); the caller throws at the end.
 */
public final class ModelDecoder {
  private ModelDecoder() {}

  public static Domain domain(DecodeNode n) {
    Domain.Builder b = Domain.builder(Objects.requireNonNullElse(n.name(DOMAIN, true), ""));
    b.span(n.span());
    b.requirements(n.tokens(REQUIREMENTS, Tokens.Kind.REQUIREMENT));
    b.context(context(n));
    b.types(list(n, TYPES, v -> typed(v, Kind.TYPE, "a type declaration", TYPE_NAME, SUPERTYPE)));
    b.constants(list(n, CONSTANTS, v -> typed(v, Kind.CONSTANT, "a constant declaration", OBJECT, OF_TYPE)));
    b.predicates(list(n, PREDICATES, ModelDecoder::predicate));
    b.functions(list(n, FUNCTIONS, ModelDecoder::function));
    b.constraints(optional(n, CONSTRAINTS, ModelDecoder::formula));
    b.structures(list(n, STRUCTURE, ModelDecoder::structure));
    return b.build();
  }

  public static Problem problem(DecodeNode n) {
    Problem.Builder b =
        Problem.builder(
            Objects.requireNonNullElse(n.name(PROBLEM, true), ""),
            Objects.requireNonNullElse(n.name(DOMAIN, true), ""));
    b.span(n.span());
    b.requirements(n.tokens(REQUIREMENTS, Tokens.Kind.REQUIREMENT));
    b.context(context(n));
    b.objects(list(n, OBJECTS, v -> typed(v, Kind.OBJECT, "an object declaration", OBJECT, OF_TYPE)));
    b.init(list(n, INIT, ModelDecoder::init));
    b.goal(optional(n, GOAL, ModelDecoder::formula));
    b.constraints(optional(n, CONSTRAINTS, ModelDecoder::formula));
    b.metric(optional(n, METRIC, ModelDecoder::metric));
    b.length(optional(n, LENGTH, ModelDecoder::length));
    return b.build();
  }

  // ---- context and declarations

  private static Context context(DecodeNode doc) {
    if (!doc.present(PDDLS_CONTEXT)) {
      return null;
    }
    return new Context(list(doc, PDDLS_CONTEXT, ModelDecoder::contextEntry), doc.span());
  }

  private static ContextEntry contextEntry(DecodeNode v) {
    return within(v.construct("a context entry"), ModelDecoder::contextEntryOf);
  }

  private static ContextEntry contextEntryOf(DecodeNode n) {
    String kind = n.kind();
    ContextEntry e;
    if (Kind.CONTEXT_REFERENCE.equals(kind) || (kind == null && n.has(DOCUMENT))) {
      IriRef iri = iri(n, DOCUMENT);
      e = iri == null ? null : new ContextReference(iri, n.span());
    } else if (kind == null || kind.equals(Kind.TERM_MAPPING)) {
      String term = n.token(TERM, true, Tokens.Kind.TERM);
      IriRef iri = iri(n, IRI);
      e = term == null || iri == null ? null : new TermMapping(term, iri, n.span());
    } else {
      n.unknownKind(kind, "a context entry", "pddls:TermMapping or pddls:ContextReference");
      e = null;
    }
    return e;
  }

  private static IriRef iri(DecodeNode n, String key) {
    String text = n.token(key, true, Tokens.Kind.IRI);
    String form = n.string(FORM, false);
    IriRef.Form f = IriRef.Form.BARE;
    if (form != null) {
      try {
        f = IriRef.Form.valueOf(form.toUpperCase(Locale.ROOT));
      } catch (IllegalArgumentException e) {
        n.badValue(FORM, form);
      }
    }
    return text == null ? null : new IriRef(text, f, n.span());
  }

  private static TypedName typed(DecodeNode v, String kind, String what, String nameKey, String typeKey) {
    return within(v.declaration(kind, what), n -> {
      String name = nameKey.equals(VARIABLE) ? n.token(nameKey, true, Tokens.Kind.VARIABLE) : n.name(nameKey, true);
      Type type = optional(n, typeKey, ModelDecoder::type);
      return name == null ? null : new TypedName(name, type, n.span());
    });
  }

  private static TypedName parameter(DecodeNode v) {
    return typed(v, Kind.PARAMETER, "a parameter", VARIABLE, OF_TYPE);
  }

  private static Type type(DecodeNode v) {
    if (v.isSymbol()) {
      String name = v.symbol();
      return name == null ? null : new Type.Primitive(name);
    }
    return within(v.either(), n -> new Type.Either(n.names(EITHER)));
  }

  private static PredicateDeclaration predicate(DecodeNode v) {
    return within(v.construct("a predicate declaration"), n -> {
      n.expectKind(Kind.PREDICATE);
      String name = n.name(PREDICATE, true);
      List<TypedName> params = list(n, PARAMETERS, ModelDecoder::parameter);
      return name == null ? null : new PredicateDeclaration(name, params, n.span());
    });
  }

  private static FunctionDeclaration function(DecodeNode v) {
    return within(v.construct("a function declaration"), n -> {
      n.expectKind(Kind.FUNCTION);
      String name = n.name(FUNCTION, true);
      List<TypedName> params = list(n, PARAMETERS, ModelDecoder::parameter);
      Type type = optional(n, OF_TYPE, ModelDecoder::type);
      return name == null ? null : new FunctionDeclaration(name, params, type, n.span());
    });
  }

  private static Structure structure(DecodeNode v) {
    return within(v.construct("a structure"), ModelDecoder::structureOf);
  }

  private static Structure structureOf(DecodeNode n) {
    String kind = n.requiredKind();
    Structure s = null;
    if (Kind.ACTION.equals(kind)) {
      String name = n.name(ACTION, true);
      List<TypedName> params = list(n, PARAMETERS, ModelDecoder::parameter);
      Formula pre = optional(n, PRECONDITION, ModelDecoder::formula);
      Effect eff = optional(n, EFFECT, ModelDecoder::effect);
      s = name == null ? null : new Action(name, params, pre, eff, n.span());
    } else if (Kind.DURATIVE_ACTION.equals(kind)) {
      String name = n.name(ACTION, true);
      List<TypedName> params = list(n, PARAMETERS, ModelDecoder::parameter);
      Formula duration = optional(n, DURATION, ModelDecoder::formula);
      Formula condition = optional(n, CONDITION, ModelDecoder::formula);
      Effect eff = optional(n, EFFECT, ModelDecoder::effect);
      s = name == null ? null : new DurativeAction(name, params, duration, condition, eff, n.span());
    } else if (Kind.DERIVED_PREDICATE.equals(kind)) {
      String name = n.name(PREDICATE, true);
      List<TypedName> params = list(n, PARAMETERS, ModelDecoder::parameter);
      Formula body = optional(n, BODY, ModelDecoder::formula);
      s = name == null ? null : new DerivedPredicate(name, params, body, n.span());
    } else {
      n.unknownKind(kind, "a structure", "pddl:Action, pddl:DurativeAction or pddl:DerivedPredicate");
    }
    return s;
  }

  // ---- formulas

  private static Formula formula(DecodeNode v) {
    return within(v.construct("a formula"), n -> {
      String kind = n.requiredKind();
      return kind == null ? null : formula(n, kind);
    });
  }

  private static Formula formula(DecodeNode n, String kind) {
    return switch (kind) {
      case Kind.ATOM -> atom(n);
      case Kind.NOT -> new Not(optional(n, OPERAND, ModelDecoder::formula), n.span());
      case Kind.AND -> new And(list(n, OPERANDS, ModelDecoder::formula), n.span());
      case Kind.OR -> new Or(list(n, OPERANDS, ModelDecoder::formula), n.span());
      case Kind.IMPLY ->
          new Imply(
              optional(n, ANTECEDENT, ModelDecoder::formula), optional(n, CONSEQUENT, ModelDecoder::formula), n.span());
      case Kind.EXISTS, Kind.FORALL ->
          new Quantified(
              kind.equals(Kind.EXISTS) ? Quantifier.EXISTS : Quantifier.FORALL,
              list(n, VARIABLES, ModelDecoder::parameter),
              optional(n, BODY, ModelDecoder::formula),
              n.span());
      case Kind.COMPARISON ->
          new Comparison(
              n.token(OPERATOR, true, Tokens.Kind.OPERATOR),
              optional(n, LEFT, ModelDecoder::expression),
              optional(n, RIGHT, ModelDecoder::expression),
              n.span());
      case Kind.PREFERENCE ->
          new Preference(
              n.token(PREFERENCE, false, Tokens.Kind.NAME), optional(n, BODY, ModelDecoder::formula), n.span());
      case Kind.TIMED -> new Timed(when(n), optional(n, BODY, ModelDecoder::formula), n.span());
      case Kind.MODAL ->
          new Modal(
              n.token(OPERATOR, true, Tokens.Kind.OPERATOR),
              n.decimals(NUMBERS),
              list(n, OPERANDS, ModelDecoder::formula),
              n.span());
      default -> {
        n.unknownKind(kind, "a formula", "pddl:Atom, pddl:And, pddl:Or, pddl:Not, pddl:Imply, pddl:Exists, "
            + "pddl:Forall, pddl:Comparison, pddl:Preference, pddl:Timed or pddl:Modal");
        yield null;
      }
    };
  }

  private static Atom atom(DecodeNode n) {
    String predicate = n.name(PREDICATE, true);
    List<Term> args = list(n, ARGUMENTS, ModelDecoder::term);
    return new Atom(Objects.requireNonNullElse(predicate, ""), args, n.span());
  }

  private static Atom atomValue(DecodeNode v) {
    return within(v.construct("an atom"), n -> {
      n.expectKind(Kind.ATOM);
      return atom(n);
    });
  }

  private static TimeSpecifier when(DecodeNode n) {
    String w = n.string(WHEN, true);
    for (TimeSpecifier t : TimeSpecifier.values()) {
      if (t.keyword().equals(w)) {
        return t;
      }
    }
    if (w != null) {
      n.badValue(WHEN, w);
    }
    return null;
  }

  // ---- effects

  private static Effect effect(DecodeNode v) {
    return within(v.construct("an effect"), n -> {
      String kind = n.requiredKind();
      return kind == null ? null : effect(n, kind);
    });
  }

  private static Effect effect(DecodeNode n, String kind) {
    switch (kind) {
      case Kind.ATOM:
        return atom(n);
      case Kind.DELETE:
        return new Delete(optional(n, ATOM, ModelDecoder::atomValue), n.span());
      case Kind.AND_EFFECT:
        return new AndEffect(list(n, EFFECTS, ModelDecoder::effect), n.span());
      case Kind.FORALL_EFFECT:
        return new ForallEffect(
            list(n, VARIABLES, ModelDecoder::parameter), optional(n, EFFECT, ModelDecoder::effect), n.span());
      case Kind.WHEN:
        return new WhenEffect(
            optional(n, CONDITION, ModelDecoder::formula), optional(n, EFFECT, ModelDecoder::effect), n.span());
      case Kind.TIMED_EFFECT:
        return new TimedEffect(when(n), optional(n, EFFECT, ModelDecoder::effect), n.span());
      default:
        String operator = kind.equals(Kind.FLUENT_UPDATE)
            ? n.token(OPERATOR, true, Tokens.Kind.OPERATOR)
            : Vocabulary.updateOperatorOf(kind).orElse(null);
        if (operator == null && !kind.equals(Kind.FLUENT_UPDATE)) {
          n.unknownKind(kind, "an effect", "pddl:Atom, pddl:Delete, pddl:AndEffect, pddl:ForallEffect, pddl:When, "
              + "pddl:Assign, pddl:Increase, pddl:Decrease, pddl:ScaleUp, pddl:ScaleDown or pddl:TimedEffect");
          return null;
        }
        return new FluentUpdate(
            operator, functionTerm(n, TARGET), optional(n, FLUENT_VALUE, ModelDecoder::expression), n.span());
    }
  }

  // ---- terms and expressions

  private static Term term(DecodeNode v) {
    Expression x = expression(v);
    if (x == null || x instanceof Term) {
      return (Term) x;
    }
    v.misplaced(Misplaced.ARGUMENT, null);
    return null;
  }

  private static FunctionTerm functionTerm(DecodeNode n, String key) {
    Expression x = optional(n, key, ModelDecoder::expression);
    if (x == null || x instanceof FunctionTerm) {
      return (FunctionTerm) x;
    }
    n.misplaced(Misplaced.TARGET, key);
    return null;
  }

  private static NumericExpression numeric(DecodeNode v) {
    Expression x = expression(v);
    if (x == null || x instanceof NumericExpression) {
      return (NumericExpression) x;
    }
    v.misplaced(Misplaced.OPERAND, null);
    return null;
  }

  private static Expression expression(DecodeNode v) {
    if (v.isNumber()) {
      BigDecimal d = v.number();
      return d == null ? null : new NumberLiteral(d, v.span());
    }
    if (v.isSymbol()) {
      String name = v.symbol();
      return name == null ? null : new ObjectName(name, v.span());
    }
    return within(v.construct("a term or expression"), n -> {
      String kind = n.requiredKind();
      return kind == null ? null : expression(n, kind);
    });
  }

  private static Expression expression(DecodeNode n, String kind) {
    switch (kind) {
      case Kind.VARIABLE:
        String name = n.token(VARIABLE, true, Tokens.Kind.VARIABLE);
        return name == null ? null : new Variable(name, n.span());
      case Kind.FUNCTION_TERM:
        String f = n.name(FUNCTION, true);
        List<Term> args = list(n, ARGUMENTS, ModelDecoder::term);
        return f == null ? null : new FunctionTerm(f, args, n.span());
      case Kind.ARITHMETIC:
        return new Arithmetic(
            n.token(OPERATOR, true, Tokens.Kind.OPERATOR), list(n, OPERANDS, ModelDecoder::numeric), n.span());
      case Kind.IS_VIOLATED:
        return new IsViolated(n.token(PREFERENCE, true, Tokens.Kind.NAME), n.span());
      default:
        SpecialValue.Kind special = Vocabulary.specialOf(kind).orElse(null);
        if (special != null) {
          return new SpecialValue(special, n.span());
        }
        n.unknownKind(kind, "a term or expression", "pddl:Variable, pddl:FunctionTerm, pddl:Arithmetic, "
            + "pddl:IsViolated, pddl:TotalTime, pddl:Duration, pddl:ContinuousTime, pddl:Undefined, or a "
            + "{\"@value\": \"1.5\", \"@type\": \"xsd:decimal\"} number");
        return null;
    }
  }

  // ---- problems

  private static InitElement init(DecodeNode v) {
    return within(v.construct("an initial state element"), ModelDecoder::initOf);
  }

  private static InitElement initOf(DecodeNode n) {
    String kind = n.requiredKind();
    InitElement e = null;
    if (Kind.ATOM.equals(kind)) {
      e = atom(n);
    } else if (Kind.NOT.equals(kind)) {
      e = new Not(optional(n, OPERAND, ModelDecoder::formula), n.span());
    } else if (Kind.FLUENT_ASSIGNMENT.equals(kind)) {
      e = new FluentAssignment(
          functionTerm(n, TARGET), optional(n, FLUENT_VALUE, ModelDecoder::expression), n.span());
    } else if (Kind.TIMED_LITERAL.equals(kind)) {
      BigDecimal time = n.decimal(TIME);
      e = new TimedLiteral(time, optional(n, LITERAL, ModelDecoder::init), n.span());
    } else {
      n.unknownKind(kind, "an initial state element",
          "pddl:Atom, pddl:Not, pddl:FluentAssignment or pddl:TimedLiteral");
    }
    return e;
  }

  private static Metric metric(DecodeNode v) {
    return within(v.construct("a metric"), ModelDecoder::metricOf);
  }

  private static Metric metricOf(DecodeNode n) {
    n.expectKind(Kind.METRIC);
    String o = n.string(OPTIMIZATION, true);
    Optimization opt = null;
    for (Optimization candidate : Optimization.values()) {
      if (candidate.keyword().equals(o)) {
        opt = candidate;
      }
    }
    if (o != null && opt == null) {
      n.badValue(OPTIMIZATION, o);
    }
    return new Metric(opt, optional(n, EXPRESSION, ModelDecoder::numeric), n.span());
  }

  private static Length length(DecodeNode v) {
    return within(v.construct("a length"), n -> {
      n.expectKind(Kind.LENGTH);
      return new Length(n.integer(SERIAL), n.integer(PARALLEL), n.span());
    });
  }

  // ---- members

  /** The construct read by the body, then its unread members reported; null when it is no construct. */
  private static <T> T within(DecodeNode n, Function<DecodeNode, T> body) {
    if (n == null) {
      return null;
    }
    T t = body.apply(n);
    n.finish();
    return t;
  }

  private static <T> List<T> list(DecodeNode n, String key, Function<DecodeNode, T> item) {
    List<T> out = new ArrayList<>();
    for (DecodeNode v : n.items(key)) {
      T t = item.apply(v);
      if (t != null) {
        out.add(t);
      }
    }
    return out;
  }

  private static <T> T optional(DecodeNode n, String key, Function<DecodeNode, T> item) {
    DecodeNode v = n.member(key);
    return v == null ? null : item.apply(v);
  }
}

package org.pddls.resolver.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.Action;
import org.pddls.core.model.And;
import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Arithmetic;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.Delete;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.Effect;
import org.pddls.core.model.Expression;
import org.pddls.core.model.FluentAssignment;
import org.pddls.core.model.FluentUpdate;
import org.pddls.core.model.ForallEffect;
import org.pddls.core.model.Formula;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.Imply;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.IsViolated;
import org.pddls.core.model.Metric;
import org.pddls.core.model.Modal;
import org.pddls.core.model.Not;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.NumericExpression;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Or;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Preference;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.SpecialValue;
import org.pddls.core.model.Structure;
import org.pddls.core.model.Term;
import org.pddls.core.model.Timed;
import org.pddls.core.model.TimedEffect;
import org.pddls.core.model.TimedLiteral;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.Variable;
import org.pddls.core.model.WhenEffect;
import org.pddls.jena.context.SymbolKind;

/**
 * A renaming of symbols (per kind, PDDL's case-insensitive names) applied to every construct of the model:
 * the one place that knows where each kind of name occurs. Objects and constants share one namespace, as in
 * PDDL terms. Names not renamed are kept as written. Immutable once built.
 */
public final class Renaming {

  private final Map<SymbolKind, Map<String, String>> map = new HashMap<>();

  /** Records that {@code from} is written {@code to}; a name renamed to itself is ignored. */
  public void put(SymbolKind kind, String from, String to) {
    if (!PddlNames.same(from, to)) {
      map.computeIfAbsent(normal(kind), k -> new HashMap<>()).put(PddlNames.key(from), to);
    }
  }

  public boolean isEmpty() {
    return map.isEmpty();
  }

  public String name(SymbolKind kind, String name) {
    Map<String, String> m = map.get(normal(kind));
    return m == null ? name : m.getOrDefault(PddlNames.key(name), name);
  }

  private static SymbolKind normal(SymbolKind kind) {
    return kind == SymbolKind.CONSTANT ? SymbolKind.OBJECT : kind;
  }


  // --- declarations ---------------------------------------------------------------------------------

  public TypedName typeDeclaration(TypedName t) {
    return new TypedName(name(SymbolKind.TYPE, t.name()), type(t.type()), t.span());
  }

  public TypedName object(TypedName t) {
    return new TypedName(name(SymbolKind.OBJECT, t.name()), type(t.type()), t.span());
  }

  public TypedName parameter(TypedName t) {
    return new TypedName(t.name(), type(t.type()), t.span());
  }

  public Type type(Type type) {
    if (type == null) {
      return null;
    }
    if (type instanceof Type.Primitive p) {
      return new Type.Primitive(name(SymbolKind.TYPE, p.name()));
    }
    return new Type.Either(type.names().stream().map(n -> name(SymbolKind.TYPE, n)).distinct().toList());
  }

  public PredicateDeclaration predicate(PredicateDeclaration p) {
    return new PredicateDeclaration(name(SymbolKind.PREDICATE, p.name()), params(p.parameters()), p.span());
  }

  public FunctionDeclaration function(FunctionDeclaration f) {
    return new FunctionDeclaration(name(SymbolKind.FUNCTION, f.name()), params(f.parameters()), f.type(), f.span());
  }

  private List<TypedName> params(List<TypedName> ps) {
    return ps.stream().map(this::parameter).toList();
  }

  public Structure structure(Structure s) {
    if (s instanceof Action a) {
      return new Action(name(SymbolKind.ACTION, a.name()), params(a.parameters()), formula(a.precondition()),
          effect(a.effect()), a.span());
    }
    if (s instanceof DurativeAction a) {
      return new DurativeAction(name(SymbolKind.ACTION, a.name()), params(a.parameters()), formula(a.duration()),
          formula(a.condition()), effect(a.effect()), a.span());
    }
    DerivedPredicate d = (DerivedPredicate) s;
    return new DerivedPredicate(name(SymbolKind.PREDICATE, d.predicate()), params(d.parameters()),
        formula(d.body()), d.span());
  }

  // --- formulas, effects, expressions --------------------------------------------------------------

  public Atom atom(Atom a) {
    return new Atom(name(SymbolKind.PREDICATE, a.predicate()), terms(a.arguments()), a.span());
  }

  public Formula formula(Formula f) {
    if (f == null) {
      return null;
    }
    if (f instanceof Atom a) {
      return atom(a);
    }
    if (f instanceof Not n) {
      return new Not(formula(n.operand()), n.span());
    }
    if (f instanceof And a) {
      return new And(formulas(a.operands()), a.span());
    }
    if (f instanceof Or o) {
      return new Or(formulas(o.operands()), o.span());
    }
    if (f instanceof Imply i) {
      return new Imply(formula(i.antecedent()), formula(i.consequent()), i.span());
    }
    if (f instanceof Quantified q) {
      return new Quantified(q.quantifier(), params(q.variables()), formula(q.body()), q.span());
    }
    if (f instanceof Comparison c) {
      return new Comparison(c.operator(), expression(c.left()), expression(c.right()), c.span());
    }
    if (f instanceof Preference p) {
      return new Preference(p.name(), formula(p.body()), p.span());
    }
    if (f instanceof Timed t) {
      return new Timed(t.when(), formula(t.body()), t.span());
    }
    Modal m = (Modal) f;
    return new Modal(m.operator(), m.numbers(), formulas(m.operands()), m.span());
  }

  private List<Formula> formulas(List<Formula> fs) {
    List<Formula> out = new ArrayList<>(fs.size());
    fs.forEach(f -> out.add(formula(f)));
    return out;
  }

  public Effect effect(Effect e) {
    if (e == null) {
      return null;
    }
    if (e instanceof Atom a) {
      return atom(a);
    }
    if (e instanceof Delete d) {
      return new Delete(atom(d.atom()), d.span());
    }
    if (e instanceof AndEffect a) {
      return new AndEffect(a.effects().stream().map(this::effect).toList(), a.span());
    }
    if (e instanceof ForallEffect f) {
      return new ForallEffect(params(f.variables()), effect(f.effect()), f.span());
    }
    if (e instanceof WhenEffect w) {
      return new WhenEffect(formula(w.condition()), effect(w.effect()), w.span());
    }
    if (e instanceof FluentUpdate u) {
      return new FluentUpdate(u.operator(), functionTerm(u.target()), expression(u.value()), u.span());
    }
    TimedEffect t = (TimedEffect) e;
    return new TimedEffect(t.when(), effect(t.effect()), t.span());
  }

  public InitElement init(InitElement e) {
    if (e instanceof Atom a) {
      return atom(a);
    }
    if (e instanceof Not n) {
      return new Not(formula(n.operand()), n.span());
    }
    if (e instanceof FluentAssignment f) {
      return new FluentAssignment(functionTerm(f.function()), expression(f.value()), f.span());
    }
    TimedLiteral t = (TimedLiteral) e;
    return new TimedLiteral(t.time(), init(t.literal()), t.span());
  }

  public Metric metric(Metric m) {
    return m == null ? null : new Metric(m.optimization(), numeric(m.expression()), m.span());
  }

  private List<Term> terms(List<Term> ts) {
    return ts.stream().map(this::term).toList();
  }

  private Term term(Term t) {
    if (t instanceof ObjectName o) {
      return new ObjectName(name(SymbolKind.OBJECT, o.name()), o.span());
    }
    if (t instanceof FunctionTerm f) {
      return functionTerm(f);
    }
    return (Variable) t;
  }

  private FunctionTerm functionTerm(FunctionTerm f) {
    return new FunctionTerm(name(SymbolKind.FUNCTION, f.function()), terms(f.arguments()), f.span());
  }

  private Expression expression(Expression e) {
    if (e instanceof Term t) {
      return term(t);
    }
    return numeric((NumericExpression) e);
  }

  private NumericExpression numeric(NumericExpression e) {
    if (e == null) {
      return null;
    }
    if (e instanceof FunctionTerm f) {
      return functionTerm(f);
    }
    if (e instanceof Arithmetic a) {
      return new Arithmetic(a.operator(), a.operands().stream().map(this::numeric).toList(), a.span());
    }
    if (e instanceof NumberLiteral || e instanceof SpecialValue || e instanceof IsViolated) {
      return e;
    }
    throw new IllegalStateException("unknown expression " + e);
  }
}

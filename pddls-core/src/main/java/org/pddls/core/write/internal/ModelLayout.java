package org.pddls.core.write.internal;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.pddls.core.model.And;
import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Arithmetic;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.Delete;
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
import org.pddls.core.model.IriRef;
import org.pddls.core.model.IsViolated;
import org.pddls.core.model.Modal;
import org.pddls.core.model.Not;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Or;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Preference;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.SpecialValue;
import org.pddls.core.model.TermMapping;
import org.pddls.core.model.Timed;
import org.pddls.core.model.TimedEffect;
import org.pddls.core.model.TimedLiteral;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.Variable;
import org.pddls.core.model.WhenEffect;

/**
 * Turns model constructs into layout trees, one method per sealed hierarchy. Keywords are written in lower
 * case; every name keeps the spelling it has in the model.
 */
final class ModelLayout {

  private static final String OBJECT = "object";
  private static final String NUMBER = "number";

  /** The layout of constructs as written. */
  static final ModelLayout AS_WRITTEN = new ModelLayout(Naming.AS_WRITTEN);

  private final Naming naming;

  ModelLayout(Naming naming) {
    this.naming = naming;
  }

  // A nested construct is laid out when printed (see Sx.Lazy); atoms and names, most of a model, at once.
  private Sx subFormula(Formula f) {
    return f instanceof Atom a ? atom(a) : Sx.lazy(() -> formula(f));
  }

  private Sx subEffect(Effect e) {
    return e instanceof Atom a ? atom(a) : Sx.lazy(() -> effect(e));
  }

  private Sx subExpression(Expression e) {
    return e instanceof Variable || e instanceof ObjectName || e instanceof NumberLiteral
        ? expression(e)
        : Sx.lazy(() -> expression(e));
  }

  Sx formula(Formula f) {
    if (f instanceof Atom a) {
      return atom(a);
    } else if (f instanceof Not n) {
      return Sx.node(2, Sx.text("not"), subFormula(n.operand()));
    } else if (f instanceof And a) {
      return operator("and", a.operands().stream().map(this::subFormula).toList());
    } else if (f instanceof Or o) {
      return operator("or", o.operands().stream().map(this::subFormula).toList());
    } else if (f instanceof Imply i) {
      return Sx.node(2, Sx.text("imply"), subFormula(i.antecedent()), subFormula(i.consequent()));
    } else if (f instanceof Quantified q) {
      return Sx.node(
          2, Sx.text(q.quantifier().keyword()), typedList(q.variables()),
          new ModelLayout(naming.binding(q.variables())).subFormula(q.body()));
    } else if (f instanceof Comparison c) {
      return Sx.node(2, Sx.text(c.operator()), subExpression(c.left()), subExpression(c.right()));
    } else if (f instanceof Preference p) {
      return p.name() == null
          ? Sx.node(2, Sx.text("preference"), subFormula(p.body()))
          : Sx.node(3, Sx.text("preference"), Sx.text(p.name()), subFormula(p.body()));
    } else if (f instanceof Timed t) {
      return Sx.node(2, Sx.text(t.when().keyword()), subFormula(t.body()));
    } else if (f instanceof Modal m) {
      return modal(m);
    }
    throw unknown(f);
  }

  Sx effect(Effect e) {
    if (e instanceof Atom a) {
      return atom(a);
    } else if (e instanceof Delete d) {
      return Sx.node(2, Sx.text("not"), atom(d.atom()));
    } else if (e instanceof AndEffect a) {
      return operator("and", a.effects().stream().map(this::subEffect).toList());
    } else if (e instanceof ForallEffect f) {
      return Sx.node(2, Sx.text("forall"), typedList(f.variables()),
          new ModelLayout(naming.binding(f.variables())).subEffect(f.effect()));
    } else if (e instanceof WhenEffect w) {
      return Sx.node(2, Sx.text("when"), subFormula(w.condition()), subEffect(w.effect()));
    } else if (e instanceof FluentUpdate u) {
      return Sx.node(2, Sx.text(u.operator()), subExpression(u.target()), subExpression(u.value()));
    } else if (e instanceof TimedEffect t) {
      return Sx.node(2, Sx.text(t.when().keyword()), subEffect(t.effect()));
    }
    throw unknown(e);
  }

  Sx expression(Expression e) {
    if (e instanceof Variable v) {
      return Sx.text(naming.variable(v.name()));
    } else if (e instanceof ObjectName o) {
      return Sx.text(naming.object(o.name()));
    } else if (e instanceof FunctionTerm f) {
      return application(f.function(), f.arguments());
    } else if (e instanceof NumberLiteral n) {
      return Sx.text(number(n.value()));
    } else if (e instanceof Arithmetic a) {
      return operator(a.operator(), a.operands().stream().map(this::subExpression).toList());
    } else if (e instanceof SpecialValue s) {
      return Sx.text(s.kind().keyword());
    } else if (e instanceof IsViolated v) {
      return Sx.node(Sx.NEVER_BREAK, Sx.text("is-violated"), Sx.text(v.preference()));
    }
    throw unknown(e);
  }

  Sx init(InitElement e) {
    if (e instanceof Atom a) {
      return atom(a);
    } else if (e instanceof Not n) {
      return formula(n);
    } else if (e instanceof FluentAssignment a) {
      return Sx.node(1, Sx.text("="), subExpression(a.function()), subExpression(a.value()));
    } else if (e instanceof TimedLiteral t) {
      return Sx.node(2, Sx.text("at"), Sx.text(number(t.time())), init(t.literal()));
    }
    throw unknown(e);
  }

  static Sx predicate(PredicateDeclaration p) {
    return declaration(p.name(), p.parameters());
  }

  /**
   * {@code (f ?x - t) - number}. The type is left out when the model has none, unless a typed function
   * follows ({@code :functions} is a typed list too): then it is written {@code - number}, its meaning.
   */
  static Sx function(FunctionDeclaration f, boolean typedOneFollows) {
    Sx head = declaration(f.name(), f.parameters());
    if (f.type() == null && !typedOneFollows) {
      return head;
    }
    StringBuilder sb = new StringBuilder();
    appendFlat(head, sb);
    sb.append(" - ").append(f.type() == null ? NUMBER : type(f.type()));
    return Sx.text(sb.toString());
  }

  /** {@code (name ?a ?b - t)}: a predicate head, a function head, the head of a derived predicate. */
  static Sx declaration(String name, List<TypedName> parameters) {
    List<Sx> items = new ArrayList<>();
    items.add(Sx.text(name));
    items.addAll(typedGroups(parameters));
    return Sx.node(Sx.NEVER_BREAK, items);
  }

  /** {@code (?x ?y - t ?z)}, never broken. */
  static Sx typedList(List<TypedName> names) {
    return Sx.node(Sx.NEVER_BREAK, typedGroups(names));
  }

  /**
   * Consecutive names of one type as a single {@code a b c - t} item; names without a type as
   * {@code a b c}. The model's order is kept, so the grouping only merges neighbours. PDDL can leave the
   * type out only at the end of a list (elsewhere the next {@code - t} would apply), so untyped names
   * before typed ones, which only a model built in code can have, are written {@code - object}: same
   * meaning, and the output stays correct.
   */
  static List<Sx> typedGroups(List<TypedName> names) {
    int lastTyped = -1;
    for (int i = 0; i < names.size(); i++) {
      if (names.get(i).type() != null) {
        lastTyped = i;
      }
    }
    List<Sx> groups = new ArrayList<>();
    int i = 0;
    while (i < names.size()) {
      Type type = names.get(i).type();
      StringBuilder sb = new StringBuilder(names.get(i).name());
      int j = i + 1;
      while (j < names.size() && Objects.equals(names.get(j).type(), type)) {
        sb.append(' ').append(names.get(j).name());
        j++;
      }
      if (type != null) {
        sb.append(" - ").append(type(type));
      } else if (i < lastTyped) {
        sb.append(" - ").append(OBJECT);
      }
      groups.add(Sx.text(sb.toString()));
      i = j;
    }
    return groups;
  }

  static String type(Type type) {
    return type instanceof Type.Either e
        ? "(either " + String.join(" ", e.types()) + ")"
        : ((Type.Primitive) type).name();
  }

  static Sx contextEntry(ContextEntry entry) {
    return entry instanceof TermMapping m
        ? Sx.text(m.term() + " - " + iri(m.iri(), false))
        : Sx.text(iri(((ContextReference) entry).document(), true));
  }

  /** Canonical, not as written: the form is presentation (see {@link IriRef}). */
  static String iri(IriRef iri, boolean reference) {
    return switch (IriRef.canonicalForm(iri.text(), reference)) {
      case BARE -> iri.text();
      case ANGLE -> "<" + iri.text() + ">";
      case QUOTED -> "\"" + iri.text() + "\"";
    };
  }

  static String number(BigDecimal value) {
    return value.toPlainString();
  }

  /** Atoms are most of a large problem: one piece of text each, unless an argument is an object fluent. */
  private Sx atom(Atom a) {
    StringBuilder sb = new StringBuilder(16 + 8 * a.arguments().size()).append('(').append(a.predicate());
    for (org.pddls.core.model.Term t : a.arguments()) {
      if (t instanceof Variable v) {
        sb.append(' ').append(naming.variable(v.name()));
      } else if (t instanceof ObjectName o) {
        sb.append(' ').append(naming.object(o.name()));
      } else {
        return application(a.predicate(), a.arguments());
      }
    }
    return Sx.text(sb.append(')').toString());
  }

  private Sx application(String head, List<? extends Expression> arguments) {
    List<Sx> items = new ArrayList<>(arguments.size() + 1);
    items.add(Sx.text(head));
    for (Expression argument : arguments) {
      items.add(subExpression(argument));
    }
    return Sx.node(Sx.NEVER_BREAK, items);
  }

  private static Sx operator(String keyword, List<Sx> operands) {
    List<Sx> items = new ArrayList<>(operands.size() + 1);
    items.add(Sx.text(keyword));
    items.addAll(operands);
    return Sx.node(1, items);
  }

  private Sx modal(Modal m) {
    List<Sx> items = new ArrayList<>();
    items.add(Sx.text(m.operator()));
    for (BigDecimal n : m.numbers()) {
      items.add(Sx.text(number(n)));
    }
    for (Formula operand : m.operands()) {
      items.add(subFormula(operand));
    }
    return Sx.node(1 + m.numbers().size(), items);
  }

  /** One-line text of a tree, for pieces glued to other text. */
  static void appendFlat(Sx sx, StringBuilder sb) {
    LayoutPrinter.appendFlat(sx, sb);
  }

  /** The hierarchies are sealed; this only fires if a record is added to the model and not here. */
  private static IllegalStateException unknown(Object construct) {
    return new IllegalStateException("writer does not know " + construct.getClass().getName());
  }
}

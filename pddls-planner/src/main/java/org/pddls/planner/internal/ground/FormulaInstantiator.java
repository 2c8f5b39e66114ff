package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.List;
import org.pddls.planner.internal.task.NumericCondition;
import org.pddls.planner.internal.task.NumericExpr;

/**
 * Grounds lifted formulas and expressions under a binding, simplifying on the way: static atoms become
 * their initial truth, atoms the lifted reachability never reached become false, static functions become
 * their initial values, constant comparisons are decided, quantifiers are expanded over their types.
 */
final class FormulaInstantiator {

  private final AtomTable atoms;
  private final boolean[] staticPredicate;
  private final boolean[] staticFunction;
  private final NumericTable numbers;

  FormulaInstantiator(AtomTable atoms, boolean[] staticPredicate, boolean[] staticFunction, NumericTable numbers) {
    this.atoms = atoms;
    this.staticPredicate = staticPredicate;
    this.staticFunction = staticFunction;
    this.numbers = numbers;
  }

  GroundFormula ground(SchemaFormula f, int[] binding, BitSet[] types) {
    if (f instanceof SchemaFormula.Lit l) {
      int id = atoms.find(atom(l.predicate(), l.args(), binding));
      if (id < 0) {
        return l.positive() ? GroundFormula.FALSE : GroundFormula.TRUE;
      }
      if (staticPredicate[l.predicate()]) {
        return l.positive() ? GroundFormula.TRUE : GroundFormula.FALSE;
      }
      return new GroundFormula.Lit(id, l.positive());
    } else if (f instanceof SchemaFormula.Eq e) {
      boolean same = Matcher.value(e.left(), binding) == Matcher.value(e.right(), binding);
      return same == e.positive() ? GroundFormula.TRUE : GroundFormula.FALSE;
    } else if (f instanceof SchemaFormula.Junction j) {
      List<GroundFormula> parts = new ArrayList<>(j.parts().size());
      for (SchemaFormula part : j.parts()) {
        if (!add(parts, ground(part, binding, types), j.conjunction())) {
          return new GroundFormula.Const(!j.conjunction());
        }
      }
      return junction(j.conjunction(), parts);
    } else if (f instanceof SchemaFormula.Quant q) {
      List<GroundFormula> parts = new ArrayList<>();
      boolean decided = !expand(q, 0, binding, types, parts);
      for (int slot : q.slots()) {
        binding[slot] = -1;
      }
      return decided ? new GroundFormula.Const(!q.universal()) : junction(q.universal(), parts);
    } else if (f instanceof SchemaFormula.NumCmp c) {
      NumericCondition condition = new NumericCondition(
          c.comparator(), expr(c.left(), binding), expr(c.right(), binding));
      if (condition.left() instanceof NumericExpr.Constant && condition.right() instanceof NumericExpr.Constant) {
        return condition.holds(new double[0]) ? GroundFormula.TRUE : GroundFormula.FALSE;
      }
      return new GroundFormula.Num(condition);
    }
    return ((SchemaFormula.Const) f).value() ? GroundFormula.TRUE : GroundFormula.FALSE;
  }

  /** False when the quantifier is decided (a false instance of forall, a true one of exists). */
  private boolean expand(SchemaFormula.Quant q, int index, int[] binding, BitSet[] types, List<GroundFormula> parts) {
    if (index == q.slots().length) {
      return add(parts, ground(q.body(), binding, types), q.universal());
    }
    int slot = q.slots()[index];
    BitSet type = types[slot];
    for (int o = type.nextSetBit(0); o >= 0; o = type.nextSetBit(o + 1)) {
      binding[slot] = o;
      if (!expand(q, index + 1, binding, types, parts)) {
        return false;
      }
    }
    return true;
  }

  /** Adds a part to a junction; false when the part decides the junction (false in and, true in or). */
  private static boolean add(List<GroundFormula> parts, GroundFormula part, boolean conjunction) {
    if (part instanceof GroundFormula.Const c) {
      return c.value() == conjunction;
    }
    if (part instanceof GroundFormula.Junction j && j.conjunction() == conjunction) {
      parts.addAll(j.parts());
    } else {
      parts.add(part);
    }
    return true;
  }

  static GroundFormula junction(boolean conjunction, List<GroundFormula> parts) {
    if (parts.isEmpty()) {
      return new GroundFormula.Const(conjunction);
    }
    return parts.size() == 1 ? parts.get(0) : new GroundFormula.Junction(conjunction, List.copyOf(parts));
  }

  NumericExpr expr(SchemaExpr e, int[] binding) {
    if (e instanceof SchemaExpr.Num n) {
      return new NumericExpr.Constant(n.value());
    } else if (e instanceof SchemaExpr.Fun f) {
      int[] term = atom(f.function(), f.args(), binding);
      if (staticFunction[f.function()]) {
        return new NumericExpr.Constant(numbers.initial(term));
      }
      return new NumericExpr.Variable(numbers.variable(term));
    }
    SchemaExpr.Op o = (SchemaExpr.Op) e;
    return fold(new NumericExpr.Binary(o.operator(), expr(o.left(), binding), expr(o.right(), binding)));
  }

  static NumericExpr fold(NumericExpr.Binary b) {
    if (b.left() instanceof NumericExpr.Constant && b.right() instanceof NumericExpr.Constant) {
      return new NumericExpr.Constant(b.evaluate(new double[0]));
    }
    return b;
  }

  static int[] atom(int predicate, int[] args, int[] binding) {
    int[] atom = new int[args.length + 1];
    atom[0] = predicate;
    for (int i = 0; i < args.length; i++) {
      atom[i + 1] = Matcher.value(args[i], binding);
    }
    return atom;
  }
}

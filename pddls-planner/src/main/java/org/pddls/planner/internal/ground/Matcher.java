package org.pddls.planner.internal.ground;

import java.util.BitSet;
import java.util.List;

/**
 * Enumerates the bindings of a rule's variables that match its body against the indexed atoms of an
 * {@link AtomTable}: a join that binds variables from atoms (most-bound literal first, candidates from
 * the smallest index) instead of enumerating parameter cross products.
 */
final class Matcher {

  interface Sink {
    void accept(int[] binding);
  }

  private final AtomTable atoms;

  Matcher(AtomTable atoms) {
    this.atoms = atoms;
  }

  /** Joins the body literals not in {@code used} (a bit mask over body indices) given a partial binding. */
  void join(Rule rule, int[] binding, long used, Sink sink) {
    if (rule.filters().isEmpty()) {
      joinBody(rule, binding, used, sink);
      return;
    }
    IntList forced = new IntList();
    if (propagate(rule, binding, forced)) {
      joinBody(rule, binding, used, sink);
    }
    for (int i = 0; i < forced.size(); i++) {
      binding[forced.get(i)] = -1;
    }
  }

  /**
   * Binds slots that a positive equality ties to a bound term and checks the equalities whose both sides
   * are bound; false on a violated one (the slots bound so far are listed in {@code forced}).
   */
  private static boolean propagate(Rule rule, int[] binding, IntList forced) {
    boolean changed = true;
    while (changed) {
      changed = false;
      for (SchemaFormula.Eq eq : rule.filters()) {
        int l = value(eq.left(), binding);
        int r = value(eq.right(), binding);
        if (l >= 0 && r >= 0) {
          if ((l == r) != eq.positive()) {
            return false;
          }
        } else if (eq.positive() && (l >= 0 || r >= 0)) {
          int slot = SchemaFormula.slotOf(l >= 0 ? eq.right() : eq.left());
          int object = l >= 0 ? l : r;
          if (!rule.slotTypes()[slot].get(object)) {
            return false;
          }
          binding[slot] = object;
          forced.add(slot);
          changed = true;
        }
      }
    }
    return true;
  }

  private void joinBody(Rule rule, int[] binding, long used, Sink sink) {
    List<SchemaFormula.Lit> body = rule.body();
    int best = -1;
    int bestBound = -1;
    for (int i = 0; i < body.size(); i++) {
      if ((used & (1L << i)) == 0) {
        int bound = boundCount(body.get(i), binding);
        if (bound > bestBound) {
          best = i;
          bestBound = bound;
        }
      }
    }
    if (best < 0) {
      enumerateFree(rule, binding, 0, sink);
      return;
    }
    SchemaFormula.Lit lit = body.get(best);
    long nextUsed = used | (1L << best);
    int[] args = lit.args();
    if (bestBound == args.length) {
      int[] atom = new int[args.length + 1];
      atom[0] = lit.predicate();
      for (int i = 0; i < args.length; i++) {
        atom[i + 1] = value(args[i], binding);
      }
      int id = atoms.find(atom);
      if (id >= 0 && atoms.isIndexed(id)) {
        join(rule, binding, nextUsed, sink);
      }
      return;
    }
    IntList candidates = null;
    for (int i = 0; i < args.length; i++) {
      int v = value(args[i], binding);
      if (v >= 0) {
        IntList c = atoms.withArgument(lit.predicate(), i + 1, v);
        if (candidates == null || c.size() < candidates.size()) {
          candidates = c;
        }
      }
    }
    if (candidates == null) {
      candidates = atoms.withPredicate(lit.predicate());
    }
    int[] newly = new int[args.length];
    int n = candidates.size();
    for (int c = 0; c < n; c++) {
      int[] atom = atoms.atom(candidates.get(c));
      int count = bind(lit, atom, binding, rule.slotTypes(), newly);
      if (count >= 0) {
        join(rule, binding, nextUsed, sink);
        for (int k = 0; k < count; k++) {
          binding[newly[k]] = -1;
        }
      }
    }
  }

  /**
   * Binds the literal's unbound slots to the atom's objects; returns how many slots it bound (listed in
   * {@code newly}) or -1, with nothing bound, when the atom does not match.
   */
  static int bind(SchemaFormula.Lit lit, int[] atom, int[] binding, BitSet[] types, int[] newly) {
    if (atom[0] != lit.predicate()) {
      return -1;
    }
    int[] args = lit.args();
    int count = 0;
    for (int i = 0; i < args.length; i++) {
      int object = atom[i + 1];
      int a = args[i];
      boolean ok;
      if (!SchemaFormula.isSlot(a)) {
        ok = a == object;
      } else {
        int slot = SchemaFormula.slotOf(a);
        if (binding[slot] >= 0) {
          ok = binding[slot] == object;
        } else if (types[slot].get(object)) {
          binding[slot] = object;
          newly[count++] = slot;
          ok = true;
        } else {
          ok = false;
        }
      }
      if (!ok) {
        for (int k = 0; k < count; k++) {
          binding[newly[k]] = -1;
        }
        return -1;
      }
    }
    return count;
  }

  private void enumerateFree(Rule rule, int[] binding, int from, Sink sink) {
    int[] vars = rule.vars();
    for (int i = from; i < vars.length; i++) {
      int slot = vars[i];
      if (binding[slot] < 0) {
        int forced = forcedByEquality(rule, slot, binding);
        if (forced >= 0) {
          if (rule.slotTypes()[slot].get(forced)) {
            binding[slot] = forced;
            enumerateFree(rule, binding, i + 1, sink);
            binding[slot] = -1;
          }
          return;
        }
        BitSet type = rule.slotTypes()[slot];
        for (int o = type.nextSetBit(0); o >= 0; o = type.nextSetBit(o + 1)) {
          binding[slot] = o;
          enumerateFree(rule, binding, i + 1, sink);
        }
        binding[slot] = -1;
        return;
      }
    }
    for (SchemaFormula.Eq eq : rule.filters()) {
      if ((value(eq.left(), binding) == value(eq.right(), binding)) != eq.positive()) {
        return;
      }
    }
    sink.accept(binding);
  }

  /** The value a positive equality with a bound term forces on a slot, or -1. */
  private static int forcedByEquality(Rule rule, int slot, int[] binding) {
    int arg = SchemaFormula.slotArg(slot);
    for (SchemaFormula.Eq eq : rule.filters()) {
      if (eq.positive()) {
        if (eq.left() == arg && value(eq.right(), binding) >= 0) {
          return value(eq.right(), binding);
        } else if (eq.right() == arg && value(eq.left(), binding) >= 0) {
          return value(eq.left(), binding);
        }
      }
    }
    return -1;
  }

  private static int boundCount(SchemaFormula.Lit lit, int[] binding) {
    int n = 0;
    for (int a : lit.args()) {
      if (value(a, binding) >= 0) {
        n++;
      }
    }
    return n;
  }

  static int value(int arg, int[] binding) {
    return SchemaFormula.isSlot(arg) ? binding[SchemaFormula.slotOf(arg)] : arg;
  }
}

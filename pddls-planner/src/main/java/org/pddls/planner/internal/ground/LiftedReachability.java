package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.List;

/**
 * The relaxed reachability fixpoint over lifted rules, evaluated like Datalog: every action schema is a
 * rule from the positive atoms of its precondition to an "action atom" (predicate id
 * {@code actionBase + schema index}, arguments the bound slots), and every add effect a rule from that
 * action atom and its condition's positive atoms. Negative literals, disjunctions, universal conditions
 * and numeric conditions are treated as true, so the result over-approximates what is reachable; the
 * ground exploration later tightens it. Semi-naive: a new atom triggers only joins that use it, against
 * atoms already processed, so every binding is found when its last atom arrives.
 */
final class LiftedReachability {

  private record Trigger(Rule rule, int position) {}

  private static final int MAX_BODY = 60;

  private final AtomTable atoms;
  private final Matcher matcher;
  private final List<List<Trigger>> triggers = new ArrayList<>();
  private final List<Rule> unconditional = new ArrayList<>();

  LiftedReachability(AtomTable atoms, List<ActionSchema> schemas, int actionBase) {
    this.atoms = atoms;
    this.matcher = new Matcher(atoms);
    for (int s = 0; s < schemas.size(); s++) {
      ActionSchema schema = schemas.get(s);
      SchemaFormula.Lit actionAtom = actionAtom(actionBase + s, schema.bound());
      for (SchemaDnf.Clause clause : SchemaDnf.of(schema.precondition())) {
        int[] vars = concat(range(0, schema.bound()), new int[0], clause.lifted());
        addRule(rule(schema, vars, clause.conjuncts(), List.of(), List.of(actionAtom)));
      }
      for (EffectSchema effect : schema.effects()) {
        if (effect.adds().isEmpty()) {
          continue;
        }
        List<Integer> lifted = new ArrayList<>();
        List<SchemaFormula> conjuncts = Conjuncts.of(effect.condition(), lifted);
        for (SchemaDnf.Clause clause : SchemaDnf.of(conjuncts)) {
          List<Integer> allLifted = new ArrayList<>(lifted);
          allLifted.addAll(clause.lifted());
          int[] vars = concat(range(0, schema.bound()), effect.forallSlots(), allLifted);
          addRule(rule(schema, vars, clause.conjuncts(), List.of(actionAtom), effect.adds()));
        }
      }
    }
  }

  static SchemaFormula.Lit actionAtom(int predicate, int bound) {
    int[] args = new int[bound];
    for (int i = 0; i < bound; i++) {
      args[i] = SchemaFormula.slotArg(i);
    }
    return new SchemaFormula.Lit(predicate, args, true);
  }

  private static Rule rule(ActionSchema schema, int[] vars, List<SchemaFormula> conjuncts,
      List<SchemaFormula.Lit> extraBody, List<SchemaFormula.Lit> heads) {
    List<SchemaFormula.Lit> body = new ArrayList<>(extraBody);
    List<SchemaFormula.Eq> filters = new ArrayList<>();
    for (SchemaFormula c : conjuncts) {
      if (c instanceof SchemaFormula.Lit l && l.positive() && body.size() < MAX_BODY) {
        body.add(l);
      } else if (c instanceof SchemaFormula.Eq e) {
        filters.add(e);
      }
    }
    return new Rule(vars, schema.slotTypes(), body, filters, heads);
  }

  private void addRule(Rule rule) {
    if (rule.body().isEmpty()) {
      unconditional.add(rule);
      return;
    }
    for (int i = 0; i < rule.body().size(); i++) {
      int p = rule.body().get(i).predicate();
      while (triggers.size() <= p) {
        triggers.add(new ArrayList<>());
      }
      triggers.get(p).add(new Trigger(rule, i));
    }
  }

  /** Runs to the fixpoint; the table's atoms (initial ones included) are then all reached and indexed. */
  void run() {
    IntList queue = new IntList();
    for (int id = 0; id < atoms.size(); id++) {
      queue.add(id);
    }
    for (Rule rule : unconditional) {
      int[] binding = freshBinding(rule);
      matcher.join(rule, binding, 0L, b -> emit(rule, b, queue));
    }
    for (int next = 0; next < queue.size(); next++) {
      int id = queue.get(next);
      if (atoms.isIndexed(id)) {
        continue;
      }
      atoms.index(id);
      int[] atom = atoms.atom(id);
      if (atom[0] >= triggers.size()) {
        continue;
      }
      for (Trigger t : triggers.get(atom[0])) {
        Rule rule = t.rule();
        int[] binding = freshBinding(rule);
        int[] newly = new int[atom.length];
        if (Matcher.bind(rule.body().get(t.position()), atom, binding, rule.slotTypes(), newly) >= 0) {
          matcher.join(rule, binding, 1L << t.position(), b -> emit(rule, b, queue));
        }
      }
    }
  }

  private void emit(Rule rule, int[] binding, IntList queue) {
    for (SchemaFormula.Lit head : rule.heads()) {
      int[] args = head.args();
      int[] atom = new int[args.length + 1];
      atom[0] = head.predicate();
      for (int i = 0; i < args.length; i++) {
        atom[i + 1] = Matcher.value(args[i], binding);
      }
      int before = atoms.size();
      int id = atoms.intern(atom);
      if (atoms.size() > before) {
        queue.add(id);
      }
    }
  }

  private static int[] freshBinding(Rule rule) {
    int[] binding = new int[rule.slotTypes().length];
    java.util.Arrays.fill(binding, -1);
    return binding;
  }

  static int[] range(int from, int to) {
    int[] out = new int[to - from];
    for (int i = 0; i < out.length; i++) {
      out[i] = from + i;
    }
    return out;
  }

  private static int[] concat(int[] a, int[] b, List<Integer> c) {
    int[] out = new int[a.length + b.length + c.size()];
    System.arraycopy(a, 0, out, 0, a.length);
    System.arraycopy(b, 0, out, a.length, b.length);
    for (int i = 0; i < c.size(); i++) {
      out[a.length + b.length + i] = c.get(i);
    }
    return out;
  }
}

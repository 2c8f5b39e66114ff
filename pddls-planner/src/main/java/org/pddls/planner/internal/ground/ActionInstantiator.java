package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.planner.PlanningException;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/**
 * Turns every action atom the lifted reachability reached into ground actions: the precondition grounded
 * and put in DNF (one copy per clause), effects grounded for every binding of their forall variables that
 * the join over reached atoms admits, effect conditions simplified against the precondition.
 */
final class ActionInstantiator {

  /** More clauses than this in one precondition or effect condition is a blow-up, not a split. */
  static final int DNF_LIMIT = 512;

  private final Universe universe;
  private final List<ActionSchema> schemas;
  private final int actionBase;
  private final AtomTable atoms;
  private final FormulaInstantiator formulas;
  private final CostModel costModel;
  private final int totalCost;
  private final NumericTable numbers;
  private final Matcher matcher;
  private final Map<EffectSchema, Rule> effectRules = new HashMap<>();
  private final DisjunctionCompiler disjunctions;

  ActionInstantiator(Universe universe, List<ActionSchema> schemas, int actionBase, AtomTable atoms,
      FormulaInstantiator formulas, NumericTable numbers, CostModel costModel, int totalCost) {
    this.universe = universe;
    this.schemas = schemas;
    this.actionBase = actionBase;
    this.atoms = atoms;
    this.formulas = formulas;
    this.numbers = numbers;
    this.costModel = costModel;
    this.totalCost = totalCost;
    this.matcher = new Matcher(atoms);
    this.disjunctions = new DisjunctionCompiler(atoms, actionBase + schemas.size());
  }

  DisjunctionCompiler disjunctions() {
    return disjunctions;
  }

  List<ProtoAction> instantiate() {
    List<int[]> reached = new ArrayList<>();
    for (int id = 0; id < atoms.size(); id++) {
      if (atoms.atom(id)[0] >= actionBase) {
        reached.add(atoms.atom(id));
      }
    }
    reached.sort(Arrays::compare);
    List<ProtoAction> out = new ArrayList<>();
    for (int[] atom : reached) {
      atoms.deadline().check();
      instantiate(schemas.get(atom[0] - actionBase), atom, out);
    }
    if (schemas.stream().anyMatch(ActionSchema::axiom)) {
      // With axioms at hand, a compiled disjunction's fact is derived in each state like any other:
      // no action needs to delete it.
      for (ProtoAction d : disjunctions.derivations()) {
        out.add(new ProtoAction(d.name(), d.arguments(), d.precondition(), d.effects(), d.cost(), true, true));
      }
      return out;
    }
    out = disjunctions.invalidating(out);
    out.addAll(disjunctions.derivations());
    return out;
  }

  private record PendingEffect(GroundFormula condition, int[] add, int[] delete, List<NumericEffect> numeric) {}

  private void instantiate(ActionSchema schema, int[] atom, List<ProtoAction> out) {
    int[] binding = new int[schema.slotTypes().length];
    Arrays.fill(binding, -1);
    System.arraycopy(atom, 1, binding, 0, schema.bound());
    GroundFormula pre = formulas.ground(
        new SchemaFormula.Junction(true, schema.precondition()), binding, schema.slotTypes());
    if (pre instanceof GroundFormula.Const c && !c.value()) {
      return;
    }
    List<Clause> clauses = Dnf.of(pre, DNF_LIMIT);
    if (clauses == null) {
      Clause compiled = disjunctions.compile(pre, DNF_LIMIT, describe(schema, atom));
      clauses = compiled == null ? List.of() : List.of(compiled);
    }
    if (clauses.isEmpty()) {
      return;
    }
    List<PendingEffect> effects = new ArrayList<>();
    NumericExpr cost = costModel == CostModel.COST ? new NumericExpr.Constant(0) : new NumericExpr.Constant(1);
    for (EffectSchema effect : schema.effects()) {
      if (effect.forallSlots().length == 0) {
        cost = groundEffect(schema, effect, binding, effects, cost);
      } else {
        Rule rule = effectRules.computeIfAbsent(effect, e -> enumerationRule(schema, e));
        NumericExpr[] costHolder = {cost};
        matcher.join(rule, binding, 0L, b -> costHolder[0] = groundEffect(schema, effect, b, effects, costHolder[0]));
        for (int slot : effect.forallSlots()) {
          binding[slot] = -1;
        }
        cost = costHolder[0];
      }
    }
    List<String> arguments = new ArrayList<>(schema.printed());
    for (int i = 0; i < schema.printed(); i++) {
      arguments.add(universe.objectName(atom[i + 1]));
    }
    for (Clause clause : clauses) {
      List<ProtoAction.Effect> ground = new ArrayList<>();
      for (PendingEffect e : effects) {
        addEffect(schema, atom, clause, e, ground);
      }
      out.add(new ProtoAction(schema.name(), arguments, clause, ground, cost, false, schema.axiom()));
    }
  }

  private void addEffect(ActionSchema schema, int[] atom, Clause pre, PendingEffect e, List<ProtoAction.Effect> out) {
    List<Clause> conditions = Dnf.of(e.condition(), DNF_LIMIT);
    if (conditions == null) {
      throw new PlanningException("an effect condition of " + describe(schema, atom) + " has more than "
          + DNF_LIMIT + " disjuncts in disjunctive normal form (try --planner fast-downward)");
    }
    List<Clause> kept = new ArrayList<>();
    for (Clause c : conditions) {
      if (Clause.intersects(c.positive(), pre.negative()) || Clause.intersects(c.negative(), pre.positive())) {
        continue;
      }
      List<org.pddls.planner.internal.task.NumericCondition> num = new ArrayList<>(c.numeric());
      num.removeAll(pre.numeric());
      kept.add(new Clause(minus(c.positive(), pre.positive()), minus(c.negative(), pre.negative()), num));
    }
    if (kept.size() > 1 && !e.numeric().isEmpty()) {
      // Overlapping clauses would apply an increase twice; split only the propositional part.
      if (kept.stream().anyMatch(Clause.TRUE::equals)) {
        kept = List.of(Clause.TRUE);
      } else {
        throw new PlanningException("a numeric effect of " + describe(schema, atom)
            + " has a disjunctive condition, which this planner does not split (try --planner enhsp)");
      }
    }
    if (kept.stream().anyMatch(Clause.TRUE::equals)) {
      kept = List.of(Clause.TRUE);
    }
    for (Clause c : kept) {
      out.add(new ProtoAction.Effect(c, e.add(), e.delete(), e.numeric()));
    }
  }

  private static int[] minus(int[] a, int[] b) {
    if (b.length == 0 || a.length == 0) {
      return a;
    }
    IntList out = new IntList();
    for (int v : a) {
      if (Arrays.binarySearch(b, v) < 0) {
        out.add(v);
      }
    }
    return out.toArray();
  }

  private NumericExpr groundEffect(ActionSchema schema, EffectSchema effect, int[] binding,
      List<PendingEffect> out, NumericExpr cost) {
    GroundFormula condition = formulas.ground(effect.condition(), binding, schema.slotTypes());
    if (condition instanceof GroundFormula.Const c && !c.value()) {
      return cost;
    }
    IntList add = new IntList();
    for (SchemaFormula.Lit lit : effect.adds()) {
      add.add(atoms.intern(FormulaInstantiator.atom(lit.predicate(), lit.args(), binding)));
    }
    IntList delete = new IntList();
    for (SchemaFormula.Lit lit : effect.deletes()) {
      int id = atoms.find(FormulaInstantiator.atom(lit.predicate(), lit.args(), binding));
      if (id >= 0) {
        delete.add(id);
      }
    }
    List<NumericEffect> numeric = new ArrayList<>();
    for (EffectSchema.Update u : effect.updates()) {
      NumericExpr value = formulas.expr(u.value(), binding);
      if (u.target().function() == totalCost && costModel != CostModel.VARIABLE) {
        if (costModel == CostModel.COST) {
          cost = FormulaInstantiator.fold(new NumericExpr.Binary(NumericExpr.Operator.ADD, cost, value));
        }
        continue;
      }
      int variable = numbers.variable(FormulaInstantiator.atom(u.target().function(), u.target().args(), binding));
      numeric.add(new NumericEffect(u.kind(), variable, value));
    }
    if (add.size() > 0 || delete.size() > 0 || !numeric.isEmpty()) {
      out.add(new PendingEffect(condition, add.toSortedSet(), delete.toSortedSet(), numeric));
    }
    return cost;
  }

  private static Rule enumerationRule(ActionSchema schema, EffectSchema effect) {
    List<SchemaFormula.Lit> body = new ArrayList<>();
    List<SchemaFormula.Eq> filters = new ArrayList<>();
    for (SchemaFormula c : Conjuncts.of(effect.condition(), null)) {
      if (c instanceof SchemaFormula.Lit l && l.positive() && body.size() < 60) {
        body.add(l);
      } else if (c instanceof SchemaFormula.Eq e) {
        filters.add(e);
      }
    }
    return new Rule(effect.forallSlots(), schema.slotTypes(), body, filters, List.of());
  }

  private String describe(ActionSchema schema, int[] atom) {
    StringBuilder b = new StringBuilder("(").append(schema.name());
    for (int i = 0; i < schema.printed(); i++) {
      b.append(' ').append(universe.objectName(atom[i + 1]));
    }
    return b.append(')').toString();
  }
}

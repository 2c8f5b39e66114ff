package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.BitSet;
import java.util.List;
import org.pddls.core.model.Action;
import org.pddls.core.model.Atom;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.DerivedStrata;
import org.pddls.core.model.Domain;
import org.pddls.core.model.FluentAssignment;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Term;
import org.pddls.planner.PlanningException;
import org.pddls.planner.internal.Deadline;
import org.pddls.planner.internal.task.GroundTask;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Grounds a PDDL domain and problem into a {@link GroundTask}. The stages: refuse unsupported features;
 * normalize actions, rules of derived predicates (as actions adding their head) and goal (NNF,
 * existentials lifted, effects flattened); lifted relaxed reachability
 * (a Datalog-style join, never a parameter cross product); instantiate the reached action bindings
 * (static atoms and functions folded, quantifiers expanded, disjunctions split); exact ground relaxed
 * exploration; assemble the task and name the goal literals proven unreachable.
 */
public final class Grounder {

  private static final Logger LOG = LoggerFactory.getLogger(Grounder.class);

  private Grounder() {}

  public static Grounding ground(Domain domain, Problem problem) {
    return ground(domain, problem, Deadline.none());
  }

  /**
   * Grounds within a deadline.
   *
   * @throws Deadline.Exceeded when the deadline passes first
   */
  public static Grounding ground(Domain domain, Problem problem, Deadline deadline) {
    try {
      return run(domain, problem, deadline);
    } catch (PlanningException | Deadline.Exceeded e) {
      throw e;
    } catch (RuntimeException e) {
      throw new PlanningException("grounding " + problem.name() + " failed: " + e, e);
    }
  }

  private static Grounding run(Domain domain, Problem problem, Deadline deadline) {
    long start = System.nanoTime();
    FeatureGuard.check(domain, problem);
    Universe universe = new Universe(domain, problem, deadline);
    ActionNormalizer normalizer = new ActionNormalizer(universe);
    List<ActionSchema> schemas = new ArrayList<>();
    for (Action action : domain.actions()) {
      schemas.add(normalizer.normalize(action));
    }
    // Rules of derived predicates ground as actions that add their head; the assembler makes them axioms.
    DerivedStrata strata = DerivedStrata.of(domain);
    List<DerivedPredicate> rules = strata.strata().stream().flatMap(List::stream).toList();
    rules.forEach(rule -> schemas.add(normalizer.normalize(rule)));
    int[] predicateLayer = new int[universe.predicateCount()];
    Arrays.fill(predicateLayer, -1);
    for (DerivedPredicate rule : rules) {
      predicateLayer[universe.predicate(rule.predicate(), rule.parameters().size())] = strata.stratum(rule.predicate());
    }
    Scope goalScope = new Scope(universe);
    SchemaFormula goal = new FormulaNormalizer(universe).normalize(problem.goal(), goalScope);

    AtomTable atoms = new AtomTable(deadline);
    NumericTable numbers = new NumericTable();
    readInit(problem, universe, atoms, numbers, deadline);
    int initialAtoms = atoms.size();

    boolean[] staticPredicate = new boolean[universe.predicateCount()];
    Arrays.fill(staticPredicate, true);
    boolean[] staticFunction = new boolean[universe.functionCount()];
    Arrays.fill(staticFunction, true);
    for (ActionSchema schema : schemas) {
      for (EffectSchema effect : schema.effects()) {
        effect.adds().forEach(l -> staticPredicate[l.predicate()] = false);
        effect.deletes().forEach(l -> staticPredicate[l.predicate()] = false);
        effect.updates().forEach(u -> staticFunction[u.target().function()] = false);
      }
    }
    int totalCost = universe.findFunction("total-cost");
    CostModel costModel = CostModel.of(problem.metric(), totalCost, schemas, goal);

    int actionBase = universe.predicateCount();
    new LiftedReachability(atoms, schemas, actionBase).run();
    long lifted = System.nanoTime();

    FormulaInstantiator formulas = new FormulaInstantiator(atoms, staticPredicate, staticFunction, numbers);
    ActionInstantiator instantiator = new ActionInstantiator(
        universe, schemas, actionBase, atoms, formulas, numbers, costModel, totalCost);
    List<ProtoAction> protos = instantiator.instantiate();
    DisjunctionCompiler disjunctions = instantiator.disjunctions();
    int[] goalBinding = new int[goalScope.size()];
    Arrays.fill(goalBinding, -1);
    GroundFormula groundGoal = formulas.ground(goal, goalBinding, goalScope.slotTypes());
    long instantiated = System.nanoTime();

    BitSet initialFacts = new BitSet();
    initialFacts.set(0, initialAtoms);
    double[] initialValues = new double[numbers.size()];
    for (int v = 0; v < initialValues.length; v++) {
      initialValues[v] = numbers.initialOf(v);
    }
    GroundExploration exploration = GroundExploration.explore(protos, initialFacts, initialValues);
    List<String> unreachable = new GoalAnalysis(
        formulas, new FormulaText(universe, goalScope.slotNames()), goalScope.slotTypes(), exploration, initialFacts)
        .unreachable(goal);
    GroundTask task = new TaskAssembler(universe, atoms, staticPredicate, actionBase, numbers, initialValues,
        exploration, initialFacts, groundGoal, disjunctions.predicate(), predicateLayer)
        .assemble(protos, groundGoal, costModel != CostModel.COST && !(disjunctions.used() && strata.strata().isEmpty()));
    long end = System.nanoTime();
    LOG.debug("grounded {}: {} facts, {} numeric variables, {} actions ({} instantiated) in {} ms"
        + " (lifted reachability {} ms, instantiation {} ms)",
        problem.name(), task.facts().size(), task.numericVariables().size(), task.actions().size(),
        protos.size(), (end - start) / 1_000_000, (lifted - start) / 1_000_000, (instantiated - lifted) / 1_000_000);
    return new Grounding(task, unreachable);
  }

  private static void readInit(Problem problem, Universe universe, AtomTable atoms, NumericTable numbers,
      Deadline deadline) {
    for (InitElement e : problem.init()) {
      deadline.check();
      if (e instanceof Atom a) {
        int[] atom = new int[a.arguments().size() + 1];
        atom[0] = universe.predicate(a.predicate(), a.arguments().size());
        for (int i = 0; i < a.arguments().size(); i++) {
          atom[i + 1] = object(a.arguments().get(i), universe);
        }
        atoms.intern(atom);
      } else if (e instanceof FluentAssignment f) {
        int[] term = new int[f.function().arguments().size() + 1];
        term[0] = universe.function(f.function().function());
        for (int i = 0; i < f.function().arguments().size(); i++) {
          term[i + 1] = object(f.function().arguments().get(i), universe);
        }
        if (!(f.value() instanceof NumberLiteral n)) {
          throw Unsupported.objectFluents();
        }
        numbers.setInitial(term, n.value().doubleValue());
      }
      // (not p) in an initial state restates the closed-world assumption.
    }
  }

  private static int object(Term t, Universe universe) {
    if (t instanceof ObjectName o) {
      return universe.object(o.name());
    }
    throw new PlanningException("the initial state may only name objects, not '" + t + "'");
  }

}

package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.List;
import org.pddls.planner.internal.task.NumericCondition;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/**
 * Exact relaxed reachability over the ground actions (delete effects and negative conditions ignored).
 * A numeric condition counts as reachable once it holds initially or once a reachable effect changes one
 * of the variables it reads (optimistic: a relaxation must not lose a reachable atom); a condition over variables nothing changes
 * is decided by the initial values. Counter-based, linear in the size of the task.
 */
final class GroundExploration {

  final BitSet reachedFacts = new BitSet();
  final BitSet reachableActions = new BitSet();
  /** Per action, which of its effects can fire. */
  final List<BitSet> firingEffects = new ArrayList<>();
  final BitSet modifiedVariables = new BitSet();
  final BitSet deletableFacts = new BitSet();

  private final double[] initialValues;
  private final List<ProtoAction> actions;

  // Units 0..A-1 are the actions (their preconditions), then one per effect (its condition, and its
  // action reached). A unit is ready when its counter of unmet conditions drops to zero.
  private final List<int[]> unitOwner = new ArrayList<>();
  private int[] remaining;
  private final List<IntList> factWatchers = new ArrayList<>();
  private final List<IntList> variableWatchers = new ArrayList<>();
  private final List<NumericCondition> watched = new ArrayList<>();
  private final IntList watchedUnit = new IntList();
  private IntList[] effectUnitsOf;

  /** Explores: the reached facts, actions and effects are in the fields once this returns. */
  static GroundExploration explore(List<ProtoAction> actions, BitSet initialFacts, double[] initialValues) {
    GroundExploration exploration = new GroundExploration(actions, initialFacts, initialValues);
    exploration.propagate(initialFacts);
    return exploration;
  }

  /**
   * Builds the units and their counters: a positive fact or a numeric condition that is false
   * initially is one unmet condition, watched by the fact or by the variables the condition reads.
   */
  private GroundExploration(List<ProtoAction> actions, BitSet initialFacts, double[] initialValues) {
    this.initialValues = initialValues;
    this.actions = actions;
    List<Clause> unitCondition = new ArrayList<>();
    for (int a = 0; a < actions.size(); a++) {
      unitOwner.add(new int[] {a, -1});
      unitCondition.add(actions.get(a).precondition());
      firingEffects.add(new BitSet());
    }
    for (int a = 0; a < actions.size(); a++) {
      List<ProtoAction.Effect> effects = actions.get(a).effects();
      for (int e = 0; e < effects.size(); e++) {
        unitOwner.add(new int[] {a, e});
        unitCondition.add(effects.get(e).condition());
      }
    }
    int units = unitOwner.size();
    remaining = new int[units];
    effectUnitsOf = new IntList[actions.size()];
    for (int u = 0; u < units; u++) {
      Clause c = unitCondition.get(u);
      int[] owner = unitOwner.get(u);
      if (owner[1] >= 0) {
        remaining[u]++;
        if (effectUnitsOf[owner[0]] == null) {
          effectUnitsOf[owner[0]] = new IntList();
        }
        effectUnitsOf[owner[0]].add(u);
      }
      for (int f : c.positive()) {
        if (!initialFacts.get(f)) {
          remaining[u]++;
          grow(factWatchers, f).add(u);
        }
      }
      for (NumericCondition n : c.numeric()) {
        if (!n.holds(initialValues)) {
          remaining[u]++;
          int w = watched.size();
          watched.add(n);
          watchedUnit.add(u);
          BitSet vars = new BitSet();
          variables(n.left(), vars);
          variables(n.right(), vars);
          for (int v = vars.nextSetBit(0); v >= 0; v = vars.nextSetBit(v + 1)) {
            grow(variableWatchers, v).add(w);
          }
        }
      }
    }
  }

  /**
   * Fires ready units until none is left: an action unit makes its effect units one condition closer,
   * an effect unit reaches its adds and modifies its numeric variables, which make the units watching
   * them closer in turn. Each unit fires at most once, each fact and variable is queued at most once.
   */
  private void propagate(BitSet initialFacts) {
    boolean[] watchDone = new boolean[watched.size()];
    reachedFacts.or(initialFacts);
    IntList readyUnits = new IntList();
    for (int u = 0; u < remaining.length; u++) {
      if (remaining[u] == 0) {
        readyUnits.add(u);
      }
    }
    IntList factQueue = new IntList();
    IntList variableQueue = new IntList();
    int nextUnit = 0;
    int nextFact = 0;
    int nextVariable = 0;
    while (nextUnit < readyUnits.size() || nextFact < factQueue.size() || nextVariable < variableQueue.size()) {
      while (nextUnit < readyUnits.size()) {
        fire(readyUnits.get(nextUnit++), readyUnits, factQueue, variableQueue);
      }
      while (nextFact < factQueue.size()) {
        int f = factQueue.get(nextFact++);
        if (f < factWatchers.size() && factWatchers.get(f) != null) {
          IntList w = factWatchers.get(f);
          for (int i = 0; i < w.size(); i++) {
            if (--remaining[w.get(i)] == 0) {
              readyUnits.add(w.get(i));
            }
          }
        }
      }
      while (nextVariable < variableQueue.size()) {
        int v = variableQueue.get(nextVariable++);
        if (v < variableWatchers.size() && variableWatchers.get(v) != null) {
          IntList w = variableWatchers.get(v);
          for (int i = 0; i < w.size(); i++) {
            int k = w.get(i);
            if (!watchDone[k]) {
              watchDone[k] = true;
              int u = watchedUnit.get(k);
              if (--remaining[u] == 0) {
                readyUnits.add(u);
              }
            }
          }
        }
      }
    }
  }

  private void fire(int u, IntList readyUnits, IntList factQueue, IntList variableQueue) {
    int[] owner = unitOwner.get(u);
    if (owner[1] < 0) {
      reachableActions.set(owner[0]);
      IntList effectUnits = effectUnitsOf[owner[0]];
      if (effectUnits != null) {
        for (int i = 0; i < effectUnits.size(); i++) {
          if (--remaining[effectUnits.get(i)] == 0) {
            readyUnits.add(effectUnits.get(i));
          }
        }
      }
      return;
    }
    firingEffects.get(owner[0]).set(owner[1]);
    ProtoAction.Effect effect = actions.get(owner[0]).effects().get(owner[1]);
    for (int f : effect.add()) {
      if (!reachedFacts.get(f)) {
        reachedFacts.set(f);
        factQueue.add(f);
      }
    }
    for (int f : effect.delete()) {
      deletableFacts.set(f);
    }
    for (NumericEffect n : effect.numeric()) {
      if (!modifiedVariables.get(n.variable())) {
        modifiedVariables.set(n.variable());
        variableQueue.add(n.variable());
      }
    }
  }

  /** Whether a numeric condition may hold in some relaxed-reachable state. */
  boolean possible(NumericCondition n) {
    if (n.holds(initialValues)) {
      return true;
    }
    BitSet vars = new BitSet();
    variables(n.left(), vars);
    variables(n.right(), vars);
    return vars.intersects(modifiedVariables);
  }

  private static IntList grow(List<IntList> lists, int index) {
    while (lists.size() <= index) {
      lists.add(null);
    }
    IntList l = lists.get(index);
    if (l == null) {
      l = new IntList();
      lists.set(index, l);
    }
    return l;
  }

  static void variables(NumericExpr e, BitSet out) {
    if (e instanceof NumericExpr.Variable v) {
      out.set(v.id());
    } else if (e instanceof NumericExpr.Binary b) {
      variables(b.left(), out);
      variables(b.right(), out);
    }
  }
}

package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.List;

/**
 * Names the goal literals relaxed reachability proves unreachable: the goal's conjuncts, universal ones
 * expanded to their instances, each tested on its own, printed as written.
 */
final class GoalAnalysis {

  private final FormulaInstantiator formulas;
  private final FormulaText text;
  private final BitSet[] slotTypes;
  private final GroundExploration exploration;
  private final BitSet initialFacts;

  GoalAnalysis(FormulaInstantiator formulas, FormulaText text, BitSet[] slotTypes,
      GroundExploration exploration, BitSet initialFacts) {
    this.formulas = formulas;
    this.text = text;
    this.slotTypes = slotTypes;
    this.exploration = exploration;
    this.initialFacts = initialFacts;
  }

  List<String> unreachable(SchemaFormula goal) {
    List<String> out = new ArrayList<>();
    int[] binding = new int[slotTypes.length];
    java.util.Arrays.fill(binding, -1);
    collect(goal, binding, out);
    return out;
  }

  private void collect(SchemaFormula f, int[] binding, List<String> out) {
    for (SchemaFormula c : Conjuncts.of(f, null)) {
      if (c instanceof SchemaFormula.Quant q && q.universal()) {
        expand(q, 0, binding, out);
      } else if (!possible(formulas.ground(c, binding, slotTypes))) {
        out.add(text.print(c, binding));
      }
    }
  }

  private void expand(SchemaFormula.Quant q, int index, int[] binding, List<String> out) {
    if (index == q.slots().length) {
      collect(q.body(), binding, out);
      return;
    }
    int slot = q.slots()[index];
    BitSet type = slotTypes[slot];
    for (int o = type.nextSetBit(0); o >= 0; o = type.nextSetBit(o + 1)) {
      binding[slot] = o;
      expand(q, index + 1, binding, out);
    }
    binding[slot] = -1;
  }

  boolean possible(GroundFormula f) {
    if (f instanceof GroundFormula.Const c) {
      return c.value();
    } else if (f instanceof GroundFormula.Lit l) {
      return l.positive()
          ? exploration.reachedFacts.get(l.atom())
          : !initialFacts.get(l.atom()) || exploration.deletableFacts.get(l.atom());
    } else if (f instanceof GroundFormula.Num n) {
      return exploration.possible(n.condition());
    }
    GroundFormula.Junction j = (GroundFormula.Junction) f;
    return j.conjunction()
        ? j.parts().stream().allMatch(this::possible)
        : j.parts().stream().anyMatch(this::possible);
  }
}

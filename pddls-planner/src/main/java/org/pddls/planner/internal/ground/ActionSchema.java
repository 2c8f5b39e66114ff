package org.pddls.planner.internal.ground;

import java.util.BitSet;
import java.util.List;

/**
 * A normalized action: slots {@code 0..printed-1} are its parameters, {@code printed..bound-1} the
 * variables of existential preconditions lifted to parameters (bound by reachability, never printed);
 * higher slots belong to quantifiers expanded at grounding. {@code slotTypes[s]} holds slot s's objects.
 * {@code precondition} is the conjunction left once the lifted existentials are stripped. An {@code axiom}
 * is a rule of a derived predicate read as an action: its body the precondition, its head the one add.
 */
record ActionSchema(
    String name,
    int printed,
    int bound,
    BitSet[] slotTypes,
    String[] slotNames,
    List<SchemaFormula> precondition,
    List<EffectSchema> effects,
    boolean axiom) {

  ActionSchema {
    precondition = List.copyOf(precondition);
    effects = List.copyOf(effects);
  }
}

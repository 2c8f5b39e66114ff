package org.pddls.planner.internal.ground;

import java.util.List;
import org.pddls.planner.internal.task.NumericEffect.Kind;

/**
 * One conditional effect of an action schema, flattened: for every binding of {@code forallSlots}, when
 * {@code condition} holds, delete, add and update. Unconditional effects have no slots and a true
 * condition.
 */
record EffectSchema(
    int[] forallSlots,
    SchemaFormula condition,
    List<SchemaFormula.Lit> adds,
    List<SchemaFormula.Lit> deletes,
    List<Update> updates) {

  EffectSchema {
    adds = List.copyOf(adds);
    deletes = List.copyOf(deletes);
    updates = List.copyOf(updates);
  }

  record Update(Kind kind, SchemaExpr.Fun target, SchemaExpr value) {}
}

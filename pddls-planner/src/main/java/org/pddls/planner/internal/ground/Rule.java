package org.pddls.planner.internal.ground;

import java.util.BitSet;
import java.util.List;

/**
 * A Datalog-like rule of the lifted reachability: when atoms match {@code body} (positive literals) under
 * a binding of {@code vars} that respects the slot types and {@code filters}, the {@code heads} hold.
 * Variables that no body atom binds range over their type.
 */
record Rule(int[] vars, BitSet[] slotTypes, List<SchemaFormula.Lit> body, List<SchemaFormula.Eq> filters,
    List<SchemaFormula.Lit> heads) {

  Rule {
    body = List.copyOf(body);
    filters = List.copyOf(filters);
    heads = List.copyOf(heads);
  }
}

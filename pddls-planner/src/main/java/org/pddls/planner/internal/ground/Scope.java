package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.TypedName;
import org.pddls.planner.PlanningException;

/** The variable slots of one schema (or the goal): every variable, even a shadowing one, gets its own slot. */
final class Scope {

  private final Universe universe;
  private final List<BitSet> types = new ArrayList<>();
  private final List<String> names = new ArrayList<>();
  private final Map<String, Integer> visible = new HashMap<>();

  Scope(Universe universe) {
    this.universe = universe;
  }

  /** Declares variables, returns their slots and the names they hid (to restore with {@link #close}). */
  int[] open(List<TypedName> variables, Map<String, Integer> hidden) {
    int[] slots = new int[variables.size()];
    for (int i = 0; i < slots.length; i++) {
      TypedName v = variables.get(i);
      String k = PddlNames.key(v.name());
      slots[i] = types.size();
      types.add(universe.objectsOf(v.type()));
      names.add(v.name());
      Integer previous = visible.put(k, slots[i]);
      if (!hidden.containsKey(k)) {
        hidden.put(k, previous);
      }
    }
    return slots;
  }

  void close(Map<String, Integer> hidden) {
    hidden.forEach((k, previous) -> {
      if (previous == null) {
        visible.remove(k);
      } else {
        visible.put(k, previous);
      }
    });
  }

  int slot(String variable) {
    Integer slot = visible.get(PddlNames.key(variable));
    if (slot == null) {
      throw new PlanningException("variable '" + variable + "' is not bound by a parameter or quantifier");
    }
    return slot;
  }

  int size() {
    return types.size();
  }

  BitSet[] slotTypes() {
    return types.toArray(new BitSet[0]);
  }

  String[] slotNames() {
    return names.toArray(new String[0]);
  }
}

package org.pddls.planner.validate.internal;

import java.util.HashMap;
import java.util.Map;
import org.pddls.core.model.PddlNames;

/** The objects bound to variables (keys lower-cased, with their {@code ?}) while a formula is evaluated. */
final class Bindings {
  private final Map<String, Integer> values = new HashMap<>();

  /** Binds {@code variable}; returns the value it shadowed (null if none), for {@link #restore}. */
  Integer bind(String variable, int object) {
    return values.put(PddlNames.key(variable), object);
  }

  void restore(String variable, Integer previous) {
    if (previous == null) {
      values.remove(PddlNames.key(variable));
    } else {
      values.put(PddlNames.key(variable), previous);
    }
  }

  /** The bound object, or -1 when the variable is free. */
  int get(String variable) {
    Integer value = values.get(PddlNames.key(variable));
    return value == null ? -1 : value;
  }
}

package org.pddls.core.check.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.TypedName;

/** The variables bound where a formula or effect is checked: parameters, then nested quantifiers. */
final class Scope {

  private final List<Map<String, TypedName>> frames = new ArrayList<>();

  /** A scope binding nothing: problem goals, init, constraints. */
  static Scope empty() {
    return new Scope();
  }

  void push(List<TypedName> variables) {
    Map<String, TypedName> frame = new HashMap<>();
    for (TypedName v : variables) {
      frame.putIfAbsent(PddlNames.key(v.name()), v);
    }
    frames.add(frame);
  }

  void pop() {
    frames.remove(frames.size() - 1);
  }

  /** The innermost binding of a variable, or null. */
  TypedName lookup(String variable) {
    String key = PddlNames.key(variable);
    for (int i = frames.size() - 1; i >= 0; i--) {
      TypedName bound = frames.get(i).get(key);
      if (bound != null) {
        return bound;
      }
    }
    return null;
  }
}

package org.pddls.core.write.internal;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.function.UnaryOperator;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.TypedName;

/**
 * How the terms of a construct are spelled: as written, or with the free variables and the objects
 * renamed (a report that names a literal under a binding). Variables a quantifier binds inside the construct
 * are always written as they are.
 */
record Naming(UnaryOperator<String> freeVariables, UnaryOperator<String> objects, Set<String> bound) {

  static final Naming AS_WRITTEN = new Naming(UnaryOperator.identity(), UnaryOperator.identity(), Set.of());

  String variable(String name) {
    return bound.contains(PddlNames.key(name)) ? name : freeVariables.apply(name);
  }

  String object(String name) {
    return objects.apply(name);
  }

  /** The naming inside a quantifier over {@code variables}. */
  Naming binding(List<TypedName> variables) {
    if (this == AS_WRITTEN) {
      return this;
    }
    Set<String> inner = new HashSet<>(bound);
    variables.forEach(v -> inner.add(PddlNames.key(v.name())));
    return new Naming(freeVariables, objects, Set.copyOf(inner));
  }
}

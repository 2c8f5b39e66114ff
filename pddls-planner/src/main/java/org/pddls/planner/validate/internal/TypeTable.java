package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypeHierarchy;
import org.pddls.core.model.TypedName;

/**
 * Which objects have which types, with the hierarchy closed transitively: an object of type {@code t}
 * is also of every ancestor of {@code t} and of {@code object}. {@code (either a b)} covers the objects of
 * {@code a} and of {@code b}, as a parameter type and as a parent type alike.
 */
final class TypeTable {
  private static final String OBJECT = TypeHierarchy.OBJECT;

  private final TypeHierarchy hierarchy;
  private final Map<String, BitSet> members = new HashMap<>();
  private final Map<List<String>, int[]> domains = new HashMap<>();
  private final BitSet all = new BitSet();

  TypeTable(List<TypedName> typeDeclarations) {
    hierarchy = TypeHierarchy.of(typeDeclarations);
  }

  /** Records that {@code object} is declared with {@code type} (null: no type, i.e. {@code object}). */
  void declare(int object, Type type) {
    all.set(object);
    members.computeIfAbsent(OBJECT, k -> new BitSet()).set(object);
    if (type == null) {
      return;
    }
    for (String name : type.names()) {
      for (String ancestor : hierarchy.selfAndAncestors(name)) {
        members.computeIfAbsent(ancestor, k -> new BitSet()).set(object);
      }
    }
    domains.clear();
  }

  /** True when {@code object} is of {@code type}; a null type (none written) admits every object. */
  boolean admits(Type type, int object) {
    if (type == null) {
      return all.get(object);
    }
    for (String name : type.names()) {
      BitSet set = members.get(PddlNames.key(name));
      if (set != null && set.get(object)) {
        return true;
      }
    }
    return false;
  }

  /** The ids of every object of {@code type}, ascending; what a quantified variable ranges over. */
  int[] objectsOf(Type type) {
    List<String> key = type == null ? List.of() : type.names().stream().map(PddlNames::key).toList();
    return domains.computeIfAbsent(key, k -> {
      if (k.isEmpty()) {
        return all.stream().toArray();
      }
      BitSet union = new BitSet();
      for (String name : k) {
        BitSet set = members.get(name);
        if (set != null) {
          union.or(set);
        }
      }
      return union.stream().toArray();
    });
  }

  /** The declared (not inherited) type names of the objects, for messages. */
  static List<String> describe(Type type) {
    return type == null ? List.of(OBJECT) : new ArrayList<>(type.names());
  }
}

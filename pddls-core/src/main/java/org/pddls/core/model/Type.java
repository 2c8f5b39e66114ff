package org.pddls.core.model;

import java.util.List;

/** A type as written after {@code -}: a primitive type name or {@code (either t1 t2 ...)}. */
public sealed interface Type permits Type.Primitive, Type.Either {

  /** The names of the primitive types this type covers. */
  List<String> names();

  static Type of(String name) {
    return new Primitive(name);
  }

  record Primitive(String name) implements Type {
    @Override
    public List<String> names() {
      return List.of(name);
    }
  }

  record Either(List<String> types) implements Type {
    public Either {
      types = List.copyOf(types);
    }

    @Override
    public List<String> names() {
      return types;
    }
  }
}

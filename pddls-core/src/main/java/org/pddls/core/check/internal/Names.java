package org.pddls.core.check.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.pddls.core.model.Type;

/** PDDL names are case-insensitive: tables are keyed by a lower-case form, the model keeps its spelling. */
final class Names {

  private Names() {}

  /** The table key of a name; allocation-free for names already in lower case (the usual case). */
  static String key(String name) {
    for (int i = 0; i < name.length(); i++) {
      if (Character.isUpperCase(name.charAt(i))) {
        return name.toLowerCase(Locale.ROOT);
      }
    }
    return name;
  }

  /** The keys of the primitive types a type covers; {@code null} (no type written) is {@code object}. */
  static List<String> typeKeys(Type type) {
    if (type == null) {
      return List.of(TypeTable.OBJECT);
    }
    List<String> names = type.names();
    if (names.size() == 1) {
      return List.of(key(names.get(0)));
    }
    List<String> keys = new ArrayList<>(names.size());
    for (String n : names) {
      keys.add(key(n));
    }
    return keys;
  }

  /** A type as the user wrote it, for messages. */
  static String show(Type type) {
    if (type == null) {
      return TypeTable.OBJECT;
    }
    return type instanceof Type.Either e
        ? "(either " + String.join(" ", e.types()) + ")"
        : ((Type.Primitive) type).name();
  }
}
